#include "afsmc_io/figures.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX kill, sigaction
#include <sys/wait.h>
#include <time.h>  // NOLINT(modernize-deprecated-headers): POSIX clock_gettime
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <utility>

#include "afsmc/math/angle.hpp"
#include "afsmc_io/atomic_file.hpp"
#include "afsmc_io/metric_fields.hpp"
#include "afsmc_io/run_outputs.hpp"
#include "gnuplot_script.hpp"

namespace afsmc::io {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------------------
// The series the run figures plot, packed into datablocks.

//! One series of a datablock: a gnuplot expression over a row of trajectory.csv (by column
//! name), in the unit the figures show.
struct Series {
  std::string key;   // how the figures ask for it, e.g. "psi"
  std::string expr;  // e.g. (deg(column("delta_s")))
  std::string what;  // for the column map in common.gp, e.g. "heading ψ, unwrapped [°]"
};

//! Where a series is: datablock $seriesB, column C (column 1 is the time t).
struct Location {
  int block = 0;
  int column = 0;
};

//! Series packed greedily into datablocks of at most 13 series besides t (gnuplot's `using`
//! takes 14 columns); a group of series (e.g. x, y, z of the path) stays in one block.
class SeriesPlan {
 public:
  static constexpr std::size_t kPerBlock = 13;

  void add_group(std::vector<Series> group) {
    if (group.empty()) return;
    if (blocks_.empty() || blocks_.back().size() + group.size() > kPerBlock) blocks_.emplace_back();
    for (Series& s : group) {
      where_[s.key] = {static_cast<int>(blocks_.size()),
                       static_cast<int>(blocks_.back().size()) + 2};
      blocks_.back().push_back(std::move(s));
    }
  }
  [[nodiscard]] bool has(const std::string& key) const { return where_.count(key) != 0; }
  [[nodiscard]] Location at(const std::string& key) const { return where_.at(key); }
  //! "$seriesB using 1:C": the series against time.
  [[nodiscard]] std::string vs_time(const std::string& key) const {
    const Location l = at(key);
    return fmt::format("$series{} using 1:{}", l.block, l.column);
  }
  [[nodiscard]] std::string block_of(const std::string& key) const {
    return fmt::format("$series{}", at(key).block);
  }
  [[nodiscard]] int column(const std::string& key) const { return at(key).column; }
  [[nodiscard]] const std::vector<std::vector<Series>>& blocks() const { return blocks_; }
  //! Whether column 1 is the time t (else the row number: no figure against time).
  [[nodiscard]] bool timed() const { return timed_; }
  void set_timed(bool timed) { timed_ = timed; }

 private:
  bool timed_ = true;
  std::vector<std::vector<Series>> blocks_;
  std::map<std::string, Location> where_;
};

std::string col(std::string_view name) {
  return fmt::format("column(\"{}\")", name);
}
std::string deg_of(std::string_view name) {
  return fmt::format("(deg({}))", col(name));
}

//! The columns "b_<channel>_<k>" (k a decimal index), ordered by k.
std::vector<std::pair<unsigned long, std::string>> singleton_columns(
    const std::vector<std::string>& columns, std::string_view channel) {
  const std::string prefix = fmt::format("b_{}_", channel);
  std::vector<std::pair<unsigned long, std::string>> found;
  for (const auto& c : columns) {
    if (c.size() <= prefix.size() || c.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = c.substr(prefix.size());
    if (digits.size() > 9 ||
        !std::all_of(digits.begin(), digits.end(), [](char d) { return d >= '0' && d <= '9'; }))
      continue;
    found.emplace_back(std::stoul(digits), c);
  }
  std::sort(found.begin(), found.end());
  return found;
}

//! An actuator figure (the fins of the REMUS, a plant's force or torque): actual column, command
//! column, symbols (enhanced text), name, figure, caption; the gnuplot variable of its amplitude
//! limit, the unit shown, and whether it is an angle (shown in degrees).
struct Fin {
  std::string actual;
  std::string command;
  std::string symbol;
  std::string command_symbol;
  std::string name;  // "stern planes"
  std::string figure;
  std::string caption;
  std::string limit = "afsmc_fin_limit";
  std::string unit = "°";
  bool degrees = true;
};
const std::vector<Fin>& remus_fins() {
  static const std::vector<Fin> fins{
      {"delta_s", "delta_s_cmd", "δ_s", "δ_{s,c}", "stern planes", "stern_planes",
       "stern-plane deflection, actual and commanded (paper Figs. 5, 9)"},
      {"delta_r", "delta_r_cmd", "δ_r", "δ_{r,c}", "rudders", "rudders",
       "rudder deflection, actual and commanded (paper Figs. 6, 10)"},
  };
  return fins;
}

//! The words of a column of a plant with generic figures (sim::ColumnInfo), or its bare name.
sim::ColumnInfo info_of(const FigureOptions& o, const std::string& column) {
  for (const sim::ColumnInfo& i : o.columns)
    if (i.name == column) return i;
  return {column, column, column, ""};
}

//! The actuators of the figures: the REMUS fins, or one per channel of a generic plant.
std::vector<Fin> fins_of(const FigureOptions& o) {
  if (o.channels.empty()) return remus_fins();
  std::vector<Fin> fins;
  for (const FigureOptions::Channel& c : o.channels) {
    const sim::ColumnInfo a = info_of(o, c.spec.actuator);
    const bool degrees = c.spec.actuator_unit == "rad";
    fins.push_back({c.spec.actuator, c.spec.actuator + "_cmd", a.symbol, a.symbol + "_c", a.words,
                    c.spec.actuator, fmt::format("{}, actual and commanded", a.words),
                    "afsmc_limit_" + c.spec.actuator, degrees ? "°" : c.spec.actuator_unit,
                    degrees});
  }
  return fins;
}

//! A series of column `name` in the unit the figures show it: degrees for an angle.
Series shown(const sim::ColumnInfo& i) {
  const bool degrees = i.unit == "rad" || i.unit == "rad/s";
  const std::string unit = i.unit == "rad" ? "°" : i.unit == "rad/s" ? "°/s" : i.unit;
  return {i.name, degrees ? deg_of(i.name) : fmt::format("({})", col(i.name)),
          fmt::format("{} {} [{}]", i.words, i.symbol, unit)};
}

SeriesPlan plan_series(const std::vector<std::string>& columns, const FigureOptions& options) {
  const auto has = [&](const char* name) {
    return std::find(columns.begin(), columns.end(), name) != columns.end();
  };
  SeriesPlan plan;
  if (!has("t")) {
    // Without time only the path can be drawn; its block's first column is the row number.
    plan.set_timed(false);
    if (has("x") && has("y") && has("z"))
      plan.add_group({{"path_x", "(column(\"x\"))", "north x [m]"},
                      {"path_y", "(column(\"y\"))", "east y [m]"},
                      {"path_z", "(column(\"z\"))", "depth z [m]"}});
    return plan;
  }
  std::vector<Series> tracking;
  if (has("z")) tracking.push_back({"z", "(column(\"z\"))", "depth z [m]"});
  if (has("z_ref")) tracking.push_back({"z_ref", "(column(\"z_ref\"))", "reference z_d [m]"});
  if (has("psi"))
    tracking.push_back({"psi", "(afsmc_psi = unwrap(column(\"psi\")), deg(afsmc_psi))",
                        "heading ψ, unwrapped [°]"});
  if (has("psi_ref"))
    tracking.push_back(
        {"psi_ref",
         has("psi") ? R"((deg(afsmc_psi + ssa(column("psi_ref") - column("psi")))))"
                    : R"((deg(column("psi_ref"))))",
         has("psi") ? "reference ψ_d, at its angle nearest ψ (the error is ssa(ψ_d − ψ)) [°]"
                    : "reference ψ_d [°]"});
  plan.add_group(std::move(tracking));
  std::vector<Series> fins;
  for (const Fin& f : fins_of(options)) {
    const auto value = [&](const std::string& c) {
      return f.degrees ? deg_of(c) : fmt::format("({})", col(c));
    };
    if (has(f.actual.c_str()))
      fins.push_back({f.actual, value(f.actual), fmt::format("{} [{}]", f.actual, f.unit)});
    if (has(f.command.c_str()))
      fins.push_back({f.command,
                      !has(f.actual.c_str()) ? value(f.command)
                      : f.degrees ? fmt::format("(differs({}, {}))", col(f.command), col(f.actual))
                                  : fmt::format("(differs_by({}, {}, {}))", col(f.command),
                                                col(f.actual), f.limit),
                      fmt::format("{} where it differs from {} visibly, else NaN [{}]", f.command,
                                  f.actual, f.unit)});
  }
  plan.add_group(std::move(fins));
  // A plant with generic figures: each channel's output and reference, the other angles of its
  // state with the value the surface asks of them (COLUMN_d), the law's columns.
  for (const FigureOptions::Channel& c : options.channels) {
    std::vector<Series> group;
    sim::ColumnInfo out = info_of(options, c.spec.output);
    if (has(out.name.c_str())) group.push_back(shown(out));
    out.name = c.spec.reference;
    if (has(out.name.c_str())) group.push_back(shown(out));
    for (const sim::ColumnInfo& i : options.columns) {
      if (i.unit != "rad" || i.name == c.spec.output || i.name == c.spec.actuator) continue;
      if (has(i.name.c_str())) group.push_back(shown(i));
      sim::ColumnInfo asked = i;
      asked.name += "_d";
      if (has(asked.name.c_str())) group.push_back(shown(asked));
    }
    plan.add_group(std::move(group));
    std::vector<Series> law;
    for (const char* prefix : {"s_", "v_", "kappa_"}) {
      const std::string name = prefix + c.suffix;
      if (has(name.c_str())) law.push_back({name, fmt::format("({})", col(name)), name});
    }
    plan.add_group(std::move(law));
    std::vector<Series> group_b;
    for (const auto& [k, name] : singleton_columns(columns, c.suffix)) {
      group_b.push_back({name, fmt::format("({})", col(name)), name});
      if (group_b.size() == SeriesPlan::kPerBlock) plan.add_group(std::exchange(group_b, {}));
    }
    plan.add_group(std::move(group_b));
  }
  if (has("x") && has("y") && has("z"))
    plan.add_group({{"path_x", "(column(\"x\"))", "north x [m]"},
                    {"path_y", "(column(\"y\"))", "east y [m]"},
                    {"path_z", "(column(\"z\"))", "depth z [m]"}});
  std::vector<Series> current;
  if (has("current_n") && has("current_e") && has("current_d"))
    current.push_back(
        {"current_speed",
         R"((sqrt(column("current_n")**2 + column("current_e")**2 + column("current_d")**2)))",
         "current speed |V_c| [m/s]"});
  for (const char* c : {"current_n", "current_e", "current_d"})
    if (has(c)) current.push_back({c, fmt::format("({})", col(c)), fmt::format("{} [m/s]", c)});
  plan.add_group(std::move(current));
  std::vector<Series> law;
  for (const char* c : {"s_pitch", "s_yaw", "v_pitch", "v_yaw", "kappa_pitch", "kappa_yaw"})
    if (has(c)) law.push_back({c, fmt::format("({})", col(c)), c});
  for (const char* c : {"phi", "theta"})
    if (has(c)) law.push_back({c, deg_of(c), fmt::format("{} [°]", c)});
  plan.add_group(std::move(law));
  for (const char* channel : {"pitch", "yaw"}) {
    std::vector<Series> group;
    for (const auto& [k, c] : singleton_columns(columns, channel)) {
      group.push_back({c, fmt::format("({})", col(c)), c});
      if (group.size() == SeriesPlan::kPerBlock) plan.add_group(std::exchange(group, {}));
    }
    plan.add_group(std::move(group));
  }
  return plan;
}

//! common.gp of a run's figure folder: the look, and the series read once per session.
std::string common_script(const SeriesPlan& plan, const FigureOptions& options) {
  std::string s =
      "# afsmc run figures: what every figure script of this folder loads first. The look\n"
      "# (fonts, colours, the same plot area in every figure), then the series the figures\n"
      "# plot, read from ../trajectory.csv by column name into datablocks ($series1, ...), in\n"
      "# the units shown (angles in degrees), once per gnuplot session (figures.gp draws every\n"
      "# figure in one session). Edit a series here and every figure follows.\n";
  s += gp::style();
  if (options.channels.empty())
    s += fmt::format("afsmc_fin_limit = {}  # the fins' amplitude limit [°]; NaN: none drawn\n",
                     std::isfinite(options.fin_limit_rad) && options.fin_limit_rad > 0
                         ? gp::number(rad2deg(options.fin_limit_rad))
                         : "NaN");
  for (const FigureOptions::Channel& c : options.channels) {
    const double limit = c.spec.actuator_limit;
    const bool shown = std::isfinite(limit) && limit > 0;
    const bool degrees = c.spec.actuator_unit == "rad";
    s += fmt::format("afsmc_limit_{} = {}  # its amplitude limit [{}]; NaN: none drawn\n",
                     c.spec.actuator, shown ? gp::number(degrees ? rad2deg(limit) : limit) : "NaN",
                     degrees ? "°" : c.spec.actuator_unit);
  }
  s += fmt::format("afsmc_zoom = {}  # the fin figures' zoomed window [s]\n",
                   gp::number(options.zoom_s > 0 ? options.zoom_s : 5.0));
  s += "if (!exists(\"afsmc_series_of\") || afsmc_series_of ne GPVAL_PWD) {\n"
       "  set datafile separator ','\n"
       "  set datafile columnheaders\n"
       "  deg(x) = x*180/pi\n"
       "  # the smallest signed angle, in (-pi, pi]\n"
       "  ssa(a) = a - 2*pi*ceil((a - pi)/(2*pi))\n"
       "  # a heading made continuous where it wraps at ±180° (state: afsmc_uw_*)\n"
       "  unwrap(x) = (afsmc_uw_off = afsmc_uw_prev != afsmc_uw_prev ? 0 : x - afsmc_uw_prev > "
       "pi ? afsmc_uw_off - 2*pi : x - afsmc_uw_prev < -pi ? afsmc_uw_off + 2*pi : "
       "afsmc_uw_off, afsmc_uw_prev = x, x + afsmc_uw_off)\n"
       "  # a command [°] where it differs from the actual by more than 0.1° (visibly), else NaN\n"
       "  differs(c, a) = abs(c - a) > pi/1800 ? deg(c) : NaN\n"
       "  # the same for an actuator in its own unit: visibly = by more than 0.1 % of its limit\n"
       "  differs_by(c, a, limit) = abs(c - a) > (limit == limit ? limit/1000 : 0) ? c : NaN\n";
  for (std::size_t b = 0; b < plan.blocks().size(); ++b) {
    const auto& block = plan.blocks()[b];
    s += fmt::format("  # $series{}: 1 t [s]", b + 1);
    for (std::size_t i = 0; i < block.size(); ++i)
      s += fmt::format("; {} {}", i + 2, block[i].what);
    s += fmt::format(
        "\n  afsmc_uw_prev = NaN\n  afsmc_uw_off = 0\n  set table $series{}\n  plot "
        "'../trajectory.csv' using ({})",
        b + 1, plan.timed() ? "column(\"t\")" : "$0");
    for (const Series& series : block)
      s += ":" + series.expr;
    s += " with table\n  unset table\n";
  }
  // The datablocks are whitespace-separated and have no header line.
  s += "  set datafile separator whitespace\n"
       "  set datafile nocolumnheaders\n";
  // The zoomed window of each fin: where its total variation over afsmc_zoom is largest (the
  // last window when it never moves); a ring of cumulative variations, in one pass.
  for (const Fin& f : fins_of(options)) {
    if (!plan.has(f.actual)) continue;
    const std::string block = plan.block_of(f.actual);
    const int c = plan.column(f.actual);
    s += fmt::format(
        "  # {0}: the {1} s window of largest total variation (zoomed panel of {2}.gp)\n"
        "  stats {3} using 1 nooutput\n"
        "  afsmc_t_first = STATS_min\n  afsmc_t_last = STATS_max\n  afsmc_n = STATS_records\n"
        "  afsmc_dt = afsmc_n > 1 ? (afsmc_t_last - afsmc_t_first)/(afsmc_n - 1) : 1\n"
        "  afsmc_w = int(floor(afsmc_zoom/afsmc_dt + 0.5))\n"
        "  afsmc_w = afsmc_w < 1 ? 1 : afsmc_w\n"
        "  array afsmc_ring[afsmc_w]\n"
        "  afsmc_i = 0\n  afsmc_tv = 0\n  afsmc_prev = 0\n  afsmc_best = 0\n"
        "  afsmc_best_t = afsmc_t_last\n"
        "  stats {3} using (afsmc_i = afsmc_i + 1, afsmc_tv = afsmc_tv + (afsmc_i > 1 ? "
        "abs(${4} - afsmc_prev) : 0), afsmc_prev = ${4}, afsmc_k = afsmc_i % afsmc_w + 1, "
        "(afsmc_i > afsmc_w && afsmc_tv - afsmc_ring[afsmc_k] > afsmc_best) ? (afsmc_best = "
        "afsmc_tv - afsmc_ring[afsmc_k], afsmc_best_t = $1) : 0, afsmc_ring[afsmc_k] = afsmc_tv, "
        "0) nooutput\n"
        "  afsmc_zoom_{0}_to = afsmc_best_t\n"
        "  afsmc_zoom_{0}_from = afsmc_best_t - afsmc_w*afsmc_dt\n"
        "  afsmc_zoom_{0}_from = afsmc_zoom_{0}_from < afsmc_t_first ? afsmc_t_first : "
        "afsmc_zoom_{0}_from\n"
        "  afsmc_zoom_{0}_to = afsmc_zoom_{0}_to > afsmc_zoom_{0}_from ? afsmc_zoom_{0}_to : "
        "afsmc_zoom_{0}_from + 1\n"
        "  afsmc_zoom_{0}_busy = afsmc_best > 0\n",
        f.actual, gp::number(options.zoom_s), f.figure, block, c);
  }
  s += "  afsmc_series_of = GPVAL_PWD\n"
       "}\n"
       "set datafile separator whitespace\n"
       "set datafile nocolumnheaders\n";
  return s;
}

// ---------------------------------------------------------------------------------------------
// The figures.

//! "TITLE: what" (or "what"), for a noenhanced title.
std::string heading_text(const FigureOptions& o, std::string_view what) {
  return o.title.empty() ? std::string(what) : fmt::format("{}: {}", o.title, what);
}

std::string header(std::string_view name, std::string_view caption) {
  return fmt::format(
      "# afsmc figure '{0}': {1}.\n"
      "# Written by afsmc (edit freely to restyle). Run from this directory: gnuplot {0}.gp\n"
      "# writes {0}.png and {0}.svg; gnuplot figures.gp draws every figure of the folder.\n"
      "reset\n"
      "load 'common.gp'\n",
      name, caption);
}

//! The common settings of a plot against time.
constexpr const char* kTimeAxis =
    "set xlabel 'time t [s]'\n"
    "set autoscale xfix\n"
    "set offsets 0, 0, graph 0.04, graph 0.04\n";

std::string element(std::string_view data, std::string_view style, std::string_view title) {
  return fmt::format("{} {} {}", data, style,
                     title.empty() ? std::string("notitle") : "title " + gp::quote(title));
}

std::string plot_command(const std::vector<std::string>& elements, std::string_view verb = "plot") {
  return fmt::format("{} {}", verb, fmt::join(elements, ", \\\n     "));
}

//! Channel c's reference in words, empty when unsaid.
std::string_view reference_of(const FigureOptions& o, std::size_t c) {
  return c < o.references.size() ? std::string_view(o.references[c]) : std::string_view();
}

std::string reference_suffix(std::string_view reference) {
  return reference.empty() ? std::string() : fmt::format(", reference {}", reference);
}

//! A figure of curves against time.
struct TimeCurve {
  std::string key;
  std::string style;
  std::string title;
};

std::optional<FigureScript> time_figure(const SeriesPlan& plan, std::string_view name,
                                        std::string_view caption, std::string_view title,
                                        std::string_view ylabel, std::string_view settings,
                                        const std::vector<TimeCurve>& curves) {
  std::vector<std::string> elements;
  for (const TimeCurve& c : curves)
    if (plan.has(c.key)) elements.push_back(element(plan.vs_time(c.key), c.style, c.title));
  if (elements.empty()) return std::nullopt;
  std::string s = header(name, caption);
  s += fmt::format("set title {} noenhanced\nset ylabel {}\n{}{}", gp::quote(title),
                   gp::quote(ylabel), kTimeAxis, settings);
  s += gp::single_output(name, plot_command(elements));
  return FigureScript{std::string(name), std::move(s)};
}

//! The limit lines of a fin panel (nothing when there is no limit): `limit` its gnuplot variable.
std::string limit_elements(bool titled, std::string_view limit = "afsmc_fin_limit",
                           std::string_view unit = "°") {
  return fmt::format(
      "{0} with lines ls 4 {1}, -{0} with lines ls 4 notitle", limit,
      titled ? fmt::format("title sprintf('limit ±%.4g{}', {})",
                           unit == "°" ? std::string("°") : " " + std::string(unit), limit)
             : std::string("notitle"));
}

std::optional<FigureScript> fin_figure(const SeriesPlan& plan, const Fin& f,
                                       const FigureOptions& o) {
  if (!plan.has(f.actual) && !plan.has(f.command)) return std::nullopt;
  std::string s = header(f.figure, f.caption);
  const std::string ylabel = fmt::format("{} {} [{}]", f.name, f.symbol, f.unit);
  s += fmt::format(
      "has_limit = {1} == {1}\n"
      "# fixed y range with the limits inside; autoscaled without a limit\n"
      "if (has_limit) {{ set yrange [-1.18*{1}:1.18*{1}] }}\n"
      "set ylabel {0}\n"
      "set xzeroaxis lt -1 lw 0.5\n",
      gp::quote(ylabel), f.limit);
  const std::string command_title = fmt::format("command {} (where it differs)", f.command_symbol);
  std::string body;
  // The whole run, with the zoomed window shaded.
  body += fmt::format(
      "  set multiplot\n"
      "  set lmargin at screen {0}\n  set rmargin at screen {1}\n"
      "  set tmargin at screen {2}\n  set bmargin at screen 0.55\n"
      "  set title {3} noenhanced\n"
      "  unset xlabel\n  set autoscale xfix\n",
      gp::kLeft, gp::kRight, gp::kTop,
      gp::quote(heading_text(o, fmt::format("{}, actual and commanded", f.name))));
  const bool zoom = plan.has(f.actual);
  if (zoom)
    body += fmt::format(
        "  set object 1 rect from afsmc_zoom_{0}_from, graph 0 to afsmc_zoom_{0}_to, graph 1 "
        "behind fc rgb '#ececec' fs solid 1.0 noborder\n",
        f.actual);
  // The command first, the actual drawn over it: the line is never hidden under the points.
  std::vector<std::string> full;
  if (plan.has(f.command))
    full.push_back(element(plan.vs_time(f.command), "with points ls 3", command_title));
  if (plan.has(f.actual))
    full.push_back(element(plan.vs_time(f.actual), "with lines ls 1 lw 1",
                           fmt::format("actual {}", f.symbol)));
  body += "  if (has_limit) {\n    " + plot_command(full) + ", \\\n     " +
          limit_elements(true, f.limit, f.unit) + "\n  } else {\n    " + plot_command(full) +
          "\n  }\n";
  if (zoom) {
    body += fmt::format(
        "  unset object 1\n"
        "  # The zoomed window: the {2} s where {0} varies most (the last {2} s if it never "
        "moves).\n"
        "  set tmargin at screen 0.40\n  set bmargin at screen {3}\n"
        "  set xlabel 'time t [s]'\n  set title offset 0, 0\n"
        "  set title sprintf('zoom: %s %.4g–%.4g s', afsmc_zoom_{0}_busy ? 'the "
        "{2} s of largest variation,' : 'the last {2} s (the {4} never moves),', "
        "afsmc_zoom_{0}_from, afsmc_zoom_{0}_to)\n"
        "  set xrange [afsmc_zoom_{0}_from:afsmc_zoom_{0}_to]\n",
        f.actual, f.figure, gp::number(o.zoom_s), gp::kBottom, f.degrees ? "fin" : f.name);
    std::vector<std::string> window;
    if (plan.has(f.command))
      window.push_back(element(plan.vs_time(f.command), "with points ls 3 pt 6 ps 0.9 lw 1.5", ""));
    window.push_back(
        element(plan.vs_time(f.actual), "with linespoints ls 1 lw 1.5 pt 7 ps 0.45", ""));
    body += "  if (has_limit) {\n    " + plot_command(window) + ", \\\n     " +
            limit_elements(false, f.limit, f.unit) + "\n  } else {\n    " + plot_command(window) +
            "\n  }\n";
  }
  body += "  unset multiplot\n";
  s += gp::multi_output(f.figure, body);
  return FigureScript{f.figure, std::move(s)};
}

//! The power spectral density of every channel's actual actuator, log–log, from ../spectrum.csv,
//! with the band edges of metrics.json's spectrum tables.
std::optional<FigureScript> spectrum_figure(const FigureOptions& o) {
  if (o.spectrum.empty()) return std::nullopt;
  std::string s = header("fin_spectrum", "power spectral density of the actual actuators");
  s += "set datafile separator ','\nset datafile columnheaders\n"
       "set logscale xy\nset format y '10^{%T}'\nset format x '%g'\nset autoscale xfix\n"
       "set grid xtics ytics mxtics lc rgb '#dddddd'\n"
       "set xlabel 'frequency f [Hz]'\n"
       "set ylabel 'power spectral density [°²/Hz] (log scale)'\n";
  for (double edge : kSpectrumBandEdgesHz)
    s += fmt::format(
        "set arrow from {0}, graph 0 to {0}, graph 1 nohead lc rgb '#555555' dt (6, 4) lw 1.5 "
        "front\n",
        gp::number(edge));
  s += fmt::format("set title {} noenhanced\n",
                   gp::quote(heading_text(o, "actuator spectra, " + o.spectrum_note)));
  std::vector<std::string> elements;
  for (std::size_t i = 0; i < o.spectrum.size(); ++i)
    elements.push_back(element(
        fmt::format(R"('../spectrum.csv' using 1:(column("{0}") > 0 ? column("{0}") : NaN))",
                    o.spectrum[i].column),
        fmt::format("with lines lt {} lw 1.5", i == 0 ? 1 : 4), o.spectrum[i].title));
  elements.push_back(element("NaN", "with lines lc rgb '#555555' dt (6, 4) lw 1.5", "band edges"));
  s += gp::single_output("fin_spectrum", plot_command(elements));
  return FigureScript{"fin_spectrum", std::move(s)};
}

//! Ranges of equal scale (1 m the same length along both axes) for the fixed plot area:
//! gnuplot code that sets xrange/yrange from the stats of `using` (x:y).
std::string equal_scale_ranges(std::string_view data, std::string_view using_xy) {
  return fmt::format(
      "stats {0} using {1} nooutput\n"
      "afsmc_px_w = {2}*({4} - {3})\nafsmc_px_h = {5}*({7} - {6})\n"
      "afsmc_span_x = STATS_max_x - STATS_min_x\nafsmc_span_y = STATS_max_y - STATS_min_y\n"
      "afsmc_m_per_px = 1.08*(afsmc_span_x/afsmc_px_w > afsmc_span_y/afsmc_px_h ? "
      "afsmc_span_x/afsmc_px_w : afsmc_span_y/afsmc_px_h)\n"
      "afsmc_m_per_px = afsmc_m_per_px > 0 ? afsmc_m_per_px : 1.0/afsmc_px_h\n"
      "afsmc_cx = (STATS_max_x + STATS_min_x)/2\nafsmc_cy = (STATS_max_y + STATS_min_y)/2\n"
      "set xrange [afsmc_cx - afsmc_m_per_px*afsmc_px_w/2:afsmc_cx + afsmc_m_per_px*afsmc_px_w/2]\n"
      "set yrange [afsmc_cy - afsmc_m_per_px*afsmc_px_h/2:afsmc_cy + "
      "afsmc_m_per_px*afsmc_px_h/2]\n",
      data, using_xy, gp::kWidth, gp::kLeft, gp::kRight, gp::kHeight, gp::kBottom, gp::kTop);
}

std::optional<FigureScript> plan_view_figure(const SeriesPlan& plan, const FigureOptions& o) {
  if (!plan.has("path_x")) return std::nullopt;
  const std::string data = plan.block_of("path_x");
  const std::string xy = fmt::format("{}:{}", plan.column("path_y"), plan.column("path_x"));
  std::string s = header("plan_view", "the path seen from above: north up, east right");
  s += fmt::format("set title {} noenhanced\nset xlabel 'east y [m]'\nset ylabel 'north x [m]'\n",
                   gp::quote(heading_text(o, "north–east plan view (equal scales)")));
  s += equal_scale_ranges(data, xy);
  s += "afsmc_rows = STATS_records\n";
  s += gp::single_output(
      "plan_view",
      plot_command({element(fmt::format("{} using {}", data, xy), "with lines ls 1", "path"),
                    element(fmt::format("{} every ::0::0 using {}", data, xy),
                            "with points pt 7 ps 1.6 lc rgb '#2ca02c'", "start"),
                    element(fmt::format("{} every ::afsmc_rows-1::afsmc_rows-1 using {}", data, xy),
                            "with points pt 5 ps 1.4 lc rgb '#dd181f'", "end")}));
  return FigureScript{"plan_view", std::move(s)};
}

std::optional<FigureScript> path_3d_figure(const SeriesPlan& plan, const FigureOptions& o) {
  if (!plan.has("path_x")) return std::nullopt;
  const std::string data = plan.block_of("path_x");
  const int cx = plan.column("path_x"), cy = plan.column("path_y"), cz = plan.column("path_z");
  std::string s = header("trajectory_3d", "the path in the earth frame, NED (paper Fig. 11)");
  s += fmt::format(
      "set title {0} noenhanced\n"
      "set xlabel 'north x [m]' rotate parallel offset 0, -0.5\n"
      "set ylabel 'east y [m]' rotate parallel offset 0, -0.5\n"
      "set zlabel 'depth z [m]' rotate parallel\n"
      "# Tight ranges; depth grows downwards; the ground track (grey) on the floor of the box.\n"
      "stats {1} using {2}:{3} nooutput\n"
      "set xrange [STATS_min_x:STATS_max_x]\nset yrange [STATS_min_y:STATS_max_y]\n"
      "stats {1} using {4} nooutput\n"
      "afsmc_z_floor = STATS_max + 0.02*(STATS_max - STATS_min) + 1e-6\n"
      "afsmc_z_top = STATS_min\n"
      "# [deep:shallow]: gnuplot ignores `reverse` on an explicit range\n"
      "set zrange [afsmc_z_floor:afsmc_z_top]\n"
      "set xyplane at afsmc_z_floor\n"
      "set view 62, 35, 1, 1.15\n"
      "set grid xtics ytics ztics\n"
      "set key at screen 0.97, screen 0.86 right top vertical samplen 3\n"
      "set title offset 0, -1.5\n"
      "set lmargin 0\nset rmargin 0\nset tmargin 0\nset bmargin 0\n",
      gp::quote(heading_text(o, "path in the earth frame (north, east, depth)")), data, cx, cy, cz);
  const std::string xyz = fmt::format("{}:{}:{}", cx, cy, cz);
  s += gp::single_output(
      "trajectory_3d",
      plot_command({element(fmt::format("{} using {}:{}:(afsmc_z_floor)", data, cx, cy),
                            "with lines lw 1.5 lc rgb '#b0b0b0'", "ground track"),
                    element(fmt::format("{} using {}", data, xyz), "with lines ls 1", "path"),
                    element(fmt::format("{} every ::0::0 using {}", data, xyz),
                            "with points pt 7 ps 1.6 lc rgb '#2ca02c'", "start")},
                   "splot"));
  return FigureScript{"trajectory_3d", std::move(s)};
}

constexpr const char* kMeasured = "with lines ls 1";
constexpr const char* kReference = "with lines ls 2";
constexpr const char* kLine = "with lines";

//! summary: six panels of the run, 2×3.
std::optional<FigureScript> summary_figure(const SeriesPlan& plan, const FigureOptions& o) {
  struct Panel {
    std::string label;
    std::string settings;
    std::vector<TimeCurve> curves;
    bool fin = false;
  };
  std::vector<Panel> candidates{
      {"depth z [m]" + reference_suffix(reference_of(o, 0)),
       "set yrange [*:*] reverse\n",
       {{"z", kMeasured, "z"}, {"z_ref", kReference, "z_d"}}},
      {"heading ψ [°]" + reference_suffix(reference_of(o, 1)),
       "",
       {{"psi", kMeasured, "ψ"}, {"psi_ref", kReference, "ψ_d"}}},
      {"stern planes δ_s [°]", "", {{"delta_s", "with lines ls 1 lw 1", "δ_s"}}, true},
      {"rudders δ_r [°]", "", {{"delta_r", "with lines ls 1 lw 1", "δ_r"}}, true},
      {"sliding variables s [rad/s]",
       "set xzeroaxis lt -1 lw 0.5\n",
       {{"s_pitch", kLine, "pitch"}, {"s_yaw", kLine, "yaw"}}},
      {"switching gains κ̂ [rad]",
       "",
       {{"kappa_pitch", kLine, "κ̂ pitch"}, {"kappa_yaw", kLine, "κ̂ yaw"}}},
      {"attitude [°]",
       "set xzeroaxis lt -1 lw 0.5\n",
       {{"phi", kLine, "roll φ"}, {"theta", kLine, "pitch θ"}}},
  };
  std::vector<std::string> panels;
  for (const Panel& p : candidates) {
    if (panels.size() == 6) break;
    std::vector<std::string> elements;
    for (const TimeCurve& c : p.curves)
      if (plan.has(c.key)) elements.push_back(element(plan.vs_time(c.key), c.style, c.title));
    if (elements.empty()) continue;
    // Each panel undoes what the one before it set (a `reset` inside a multiplot would also
    // undo the panel's place); its place is set below, at screen fractions.
    std::string text = fmt::format(
        "  set yrange [*:*] noreverse\n  unset xzeroaxis\n  set title offset 0, 0\n"
        "  set key top right horizontal samplen 2 spacing 1 width 0 opaque box lc rgb "
        "'#bbbbbb' font ',10'\n"
        "  set title {} font ',12'\n"
        "  set xlabel 'time t [s]' font ',10'\n  set tics font ',10'\n"
        "  set autoscale xfix\n  set offsets 0, 0, graph 0.08, graph 0.08\n  {}",
        gp::quote(p.label), p.settings);
    if (p.fin) {
      text +=
          "  if (afsmc_fin_limit == afsmc_fin_limit) {\n"
          "    set yrange [-1.18*afsmc_fin_limit:1.18*afsmc_fin_limit]\n    " +
          plot_command(elements) + ", \\\n     " + limit_elements(true) + "\n  } else {\n    " +
          plot_command(elements) + "\n  }\n";
    } else {
      text += "  " + plot_command(elements) + "\n";
    }
    panels.push_back(std::move(text));
  }
  if (panels.size() < 2) return std::nullopt;
  const std::size_t rows = panels.size() > 3 ? 2 : 1, cols = (panels.size() + rows - 1) / rows;
  std::string s = header("summary", "the run at a glance: six panels");
  std::string body = fmt::format("  set multiplot title {} noenhanced font ',14'\n",
                                 gp::quote(heading_text(o, "summary")));
  // The panels on a fixed grid (screen fractions): the same plot areas in every summary.
  constexpr double kL = 0.05, kR = 0.985, kB = 0.07, kT = 0.9, kGapX = 0.06, kGapY = 0.13;
  const double w = (kR - kL - kGapX * static_cast<double>(cols - 1)) / static_cast<double>(cols);
  const double h = (kT - kB - kGapY * static_cast<double>(rows - 1)) / static_cast<double>(rows);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double left = kL + static_cast<double>(i % cols) * (w + kGapX);
    const std::size_t row = i / cols;
    const double top = kT - static_cast<double>(row) * (h + kGapY);
    body += fmt::format(
        "  set lmargin at screen {}\n  set rmargin at screen {}\n"
        "  set tmargin at screen {}\n  set bmargin at screen {}\n",
        gp::number(left), gp::number(left + w), gp::number(top), gp::number(top - h));
    body += panels[i];
  }
  body += "  unset multiplot\n";
  s += gp::multi_output("summary", body, 1500, 900);
  return FigureScript{"summary", std::move(s)};
}

//! The figures of a plant with generic figures (FigureOptions::channels), per channel: its
//! output and reference, each angle of its state with the value the surface asks of it, its
//! actuator (as the fins: whole run, zoomed window, limits), s, Vₛ = ½s² with its band, κ̂, B̂;
//! then the actuator spectra.
std::vector<std::optional<FigureScript>> generic_figures(const SeriesPlan& plan,
                                                         const std::vector<std::string>& columns,
                                                         const FigureOptions& o) {
  std::vector<std::optional<FigureScript>> figures;
  const std::vector<Fin> fins = fins_of(o);
  for (std::size_t c = 0; c < o.channels.size(); ++c) {
    const FigureOptions::Channel& ch = o.channels[c];
    const Series out = shown(info_of(o, ch.spec.output));
    const sim::ColumnInfo words = info_of(o, ch.spec.output);
    figures.push_back(time_figure(
        plan, ch.spec.name, fmt::format("{} and its reference", words.words),
        heading_text(
            o, fmt::format("{} {}{}", words.words, words.symbol, reference_suffix(ch.reference))),
        out.what, "",
        {{ch.spec.output, kMeasured, fmt::format("{} {}", words.words, words.symbol)},
         {ch.spec.reference, kReference, "reference"}}));
    for (const sim::ColumnInfo& i : o.columns) {
      if (i.unit != "rad" || i.name == ch.spec.output) continue;
      figures.push_back(time_figure(
          plan, i.name, fmt::format("{}, and the value the surface's φ₁ asks of it", i.words),
          heading_text(o, fmt::format("{} {}", i.words, i.symbol)), shown(i).what,
          "set xzeroaxis lt -1 lw 0.5\n",
          {{i.name, kMeasured, fmt::format("{} {}", i.words, i.symbol)},
           {i.name + "_d", kReference, fmt::format("asked by φ₁ (Eq. (21)), {}_d", i.symbol)}}));
    }
    if (c < fins.size()) figures.push_back(fin_figure(plan, fins[c], o));
    const std::string& x = ch.suffix;
    figures.push_back(time_figure(plan, "sliding", "the sliding variable s of Eq. (31)",
                                  heading_text(o, "sliding variable s, Eq. (31)"),
                                  fmt::format("sliding variable s [{}]", ch.s_unit),
                                  "set xzeroaxis lt -1 lw 0.5\n", {{"s_" + x, kLine, "s"}}));
    std::string bands = "set logscale y\nset format y '10^{%T}'\n";
    std::string band_text;
    if (std::isfinite(ch.band) && ch.band > 0.0) {
      bands += fmt::format(
          "set arrow from graph 0, first {0} to graph 1, first {0} nohead lc rgb '#333333' dt "
          "(6, 4) lw 1.5\n",
          gp::number(0.5 * ch.band * ch.band));
      band_text = fmt::format(" (dashed: ½Φ² of the band, Φ = {})", gp::number(ch.band));
    }
    figures.push_back(time_figure(
        plan, "lyapunov", "Vₛ = ½s², the measurable part of the Lyapunov function Eq. (57)",
        heading_text(o, "Lyapunov Vₛ = ½s²" + band_text),
        fmt::format("Vₛ = ½s² [({})²] (log scale)", ch.s_unit), bands, {{"v_" + x, kLine, "Vₛ"}}));
    const std::string u_unit = c < fins.size() ? fins[c].unit : "";
    figures.push_back(time_figure(plan, "adaptive_gains", "the adapted switching gain κ̂, Eq. (56)",
                                  heading_text(o, "adapted switching gain κ̂"),
                                  fmt::format("switching gain κ̂ [{}]", u_unit), "",
                                  {{"kappa_" + x, kLine, "κ̂"}}));
    std::vector<TimeCurve> curves;
    for (const auto& [k, name] : singleton_columns(columns, x))
      curves.push_back({name, kLine, fmt::format("b̂_{{{}}}", k + 1)});
    figures.push_back(time_figure(plan, "singletons", "the adapted fuzzy singletons B̂, Eq. (54)",
                                  heading_text(o, "fuzzy singletons B̂"),
                                  fmt::format("singletons b̂_k [{}]", u_unit),
                                  "set xzeroaxis lt -1 lw 0.5\n", curves));
  }
  figures.push_back(spectrum_figure(o));
  return figures;
}

}  // namespace

std::string describe_reference(const ReferenceConfig& r, const ReferenceUnits& units) {
  const bool degrees = units.value == "deg";
  std::string unit(units.value);  // as printed: the key's "rad_s" is rad/s
  std::replace(unit.begin(), unit.end(), '_', '/');
  const auto v = [&](double x) {
    return degrees ? fmt::format("{}°", x) : fmt::format("{} {}", x, unit);
  };
  const auto bare = [](double x) { return fmt::format("{}", x); };
  const std::string rate_unit = degrees ? "°/s" : fmt::format("{}/s", unit);
  switch (r.kind) {
    case ReferenceKind::constant:
      return v(r.value);
    case ReferenceKind::step:
      return fmt::format("step {} → {} at t = {} s", bare(r.initial), v(r.final), r.time_s);
    case ReferenceKind::shaped_step:
      return fmt::format("shaped step {} → {} at t = {} s", bare(r.initial), v(r.final), r.time_s);
    case ReferenceKind::ramp: {
      std::string s = fmt::format("ramp from {} at {} {} from t = {} s", v(r.initial), r.rate,
                                  rate_unit, r.start_s);
      if (std::isfinite(r.ramp_final)) s += fmt::format(", to {}", v(r.ramp_final));
      return s;
    }
    case ReferenceKind::schedule:
    case ReferenceKind::profile: {
      std::vector<double> values;
      if (r.kind == ReferenceKind::schedule) values.push_back(r.initial);
      for (const auto& p : r.points)
        values.push_back(p.second);
      std::string s = r.kind == ReferenceKind::schedule ? "schedule " : "profile ";
      constexpr std::size_t kShown = 6;
      for (std::size_t i = 0; i < values.size() && i < kShown; ++i)
        s += (i ? " → " : "") + bare(values[i]);
      if (values.size() > kShown) s += " → …";
      return s + (degrees ? "°" : " " + std::string(units.value));
    }
  }
  return {};
}

ChannelReferences scenario_references(const Scenario& scenario) {
  return Plants::visit(scenario.config.index(), [&](auto plant) {
    using P = decltype(plant);
    return P::references(std::get<typename P::Config>(scenario.config));
  });
}

FigureOptions figure_options(const Scenario& scenario) {
  FigureOptions o;
  o.title = scenario.name;
  for (const auto& [reference, units] : scenario_references(scenario))
    o.references.push_back(describe_reference(reference, units));
  return o;
}

FigureOptions figure_options(const Scenario& scenario, const sim::Run& run) {
  FigureOptions o = figure_options(scenario);
  if (!run.column_info().empty()) {
    o.columns.assign(run.column_info().begin(), run.column_info().end());
    std::vector<std::string> suffixes;  // of the law columns s_SUFFIX, one per channel in order
    for (const std::string& name : run.columns())
      if (name.starts_with("s_")) suffixes.push_back(name.substr(2));
    for (std::size_t c = 0; c < run.channel_count(); ++c) {
      FigureOptions::Channel ch;
      ch.spec = run.channel(c);
      if (c < o.references.size()) ch.reference = o.references[c];
      if (c < suffixes.size()) ch.suffix = suffixes[c];
      if (run.sliding(c)) {
        ch.band = run.sliding_spec(c).band;
        ch.s_unit = run.sliding_spec(c).unit;
      }
      o.channels.push_back(std::move(ch));
    }
  }
  if (o.channels.empty() && run.channel_count() > 0)  // the REMUS's figures: its fins' limit
    o.fin_limit_rad = run.channel(0).actuator_limit;
  for (std::size_t c = 0; c < run.channel_count() && c < 2 && o.channels.empty(); ++c)
    if (run.sliding(c)) (c == 0 ? o.band_pitch : o.band_yaw) = run.sliding_spec(c).band;
  const std::vector<sim::SpectrumResult> spectra = writable_spectra(run);
  if (spectra.empty()) return o;
  const sim::SpectrumResult& first = spectra.front();
  o.spectrum_note =
      fmt::format("Welch: {} Hann segments of {:g} s, Δf = {:.2g} Hz", first.segments,
                  static_cast<double>(first.segment) * first.sample_period, first.resolution());
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    const sim::ChannelSpec& ch = run.channel(c);
    std::string title = fmt::format("{} ({})", ch.actuator, ch.name);
    for (const Fin& f : fins_of(o))
      if (ch.actuator == f.actual) title = fmt::format("{} {}", f.name, f.symbol);
    o.spectrum.push_back({spectrum_column(ch), title});
  }
  return o;
}

std::vector<FigureScript> figure_scripts(const std::vector<std::string>& columns,
                                         const FigureOptions& options) {
  const SeriesPlan plan = plan_series(columns, options);
  std::vector<FigureScript> scripts;
  if (plan.blocks().empty()) return scripts;
  const FigureOptions& o = options;
  if (!o.channels.empty()) {
    scripts.push_back({"common", common_script(plan, o), false});
    for (auto& f : generic_figures(plan, columns, o))
      if (f) scripts.push_back(std::move(*f));
    if (scripts.size() == 1) scripts.clear();
    return scripts;
  }
  std::vector<std::optional<FigureScript>> figures;
  figures.push_back(
      time_figure(plan, "depth", "depth and its reference (paper Figs. 3, 7)",
                  heading_text(o, "depth z" + reference_suffix(reference_of(o, 0))),
                  "depth z [m] (positive down)", "set yrange [*:*] reverse\n",
                  {{"z", kMeasured, "depth z"}, {"z_ref", kReference, "reference z_d"}}));
  figures.push_back(time_figure(
      plan, "heading", "heading and its reference (paper Figs. 4, 8), unwrapped at ±180°",
      heading_text(o, "heading ψ" + reference_suffix(reference_of(o, 1))), "heading ψ [°]", "",
      {{"psi", kMeasured, "heading ψ"}, {"psi_ref", kReference, "reference ψ_d"}}));
  for (const Fin& f : remus_fins())
    figures.push_back(fin_figure(plan, f, o));
  figures.push_back(plan_view_figure(plan, o));
  figures.push_back(path_3d_figure(plan, o));
  figures.push_back(
      time_figure(plan, "current", "ocean current velocity in the earth frame (paper Fig. 2)",
                  heading_text(o, "ocean current, earth frame"), "current velocity [m/s]",
                  "set xzeroaxis lt -1 lw 0.5\n",
                  {{"current_speed", "with lines lw 2.5 lc rgb 'black'", "speed |V_c|"},
                   {"current_n", kLine, "north"},
                   {"current_e", kLine, "east"},
                   {"current_d", kLine, "down"}}));
  figures.push_back(time_figure(plan, "sliding",
                                "sliding variables, pitch Eq. (80) and yaw Eq. (86)",
                                heading_text(o, "sliding variables"), "sliding variable s [rad/s]",
                                "set xzeroaxis lt -1 lw 0.5\n",
                                {{"s_pitch", kLine, "pitch (depth), Eq. (80)"},
                                 {"s_yaw", kLine, "yaw (heading), Eq. (86)"}}));
  {
    // Vₛ = ½s² on a log scale, with ½Φ² of each channel's band: where the run slides.
    std::string bands = "set logscale y\nset format y '10^{%T}'\n";
    const bool same = o.band_pitch == o.band_yaw;
    std::string band_text;
    for (const auto& [band, colour] : {std::pair{o.band_pitch, 1}, std::pair{o.band_yaw, 2}}) {
      if (!(std::isfinite(band) && band > 0.0) || (same && colour == 2)) continue;
      bands += fmt::format(
          "set arrow from graph 0, first {0} to graph 1, first {0} nohead lc rgb '{1}' dt (6, 4) "
          "lw 1.5\n",
          gp::number(0.5 * band * band),
          same          ? "#333333"
          : colour == 1 ? "#1f77b4"
                        : "#ff7f0e");
      band_text += fmt::format("{}Φ = {}", band_text.empty() ? "" : ", ", gp::number(band));
    }
    figures.push_back(time_figure(
        plan, "lyapunov",
        "Vₛ = ½s², the measurable part of the Lyapunov function Eq. (57); dashed: ½Φ² of the "
        "band",
        heading_text(o, band_text.empty()
                            ? std::string("Lyapunov Vₛ = ½s²")
                            : "Lyapunov Vₛ = ½s² (dashed: ½Φ² of the band, " + band_text + ")"),
        "Vₛ = ½s² [rad²/s²] (log scale)", bands,
        {{"v_pitch", kLine, "pitch (depth)"}, {"v_yaw", kLine, "yaw (heading)"}}));
  }
  figures.push_back(time_figure(
      plan, "adaptive_gains", "adapted switching gains κ̂, Eq. (56)",
      heading_text(o, "adapted switching gains κ̂"), "switching gain κ̂ [rad]", "",
      {{"kappa_pitch", kLine, "κ̂ pitch (depth)"}, {"kappa_yaw", kLine, "κ̂ yaw (heading)"}}));
  for (const char* channel : {"pitch", "yaw"}) {
    std::vector<TimeCurve> curves;
    for (const auto& [k, c] : singleton_columns(columns, channel))
      curves.push_back({c, kLine, fmt::format("b̂_{{{}}}", k + 1)});
    const std::string name = fmt::format("singletons_{}", channel);
    const std::string which =
        std::string_view(channel) == "pitch" ? "pitch (depth)" : "yaw (heading)";
    figures.push_back(time_figure(
        plan, name, fmt::format("adapted fuzzy singletons B̂ of the {} channel, Eq. (54)", which),
        heading_text(o, fmt::format("fuzzy singletons B̂, {} channel", which)),
        fmt::format("singletons b̂_k, {} [rad]", channel), "set xzeroaxis lt -1 lw 0.5\n", curves));
  }
  figures.push_back(time_figure(
      plan, "attitude", "roll and pitch angles", heading_text(o, "roll and pitch"), "angle [°]",
      "set xzeroaxis lt -1 lw 0.5\n", {{"phi", kLine, "roll φ"}, {"theta", kLine, "pitch θ"}}));
  figures.push_back(spectrum_figure(o));
  figures.push_back(summary_figure(plan, o));
  scripts.push_back({"common", common_script(plan, o), false});
  for (auto& f : figures)
    if (f) scripts.push_back(std::move(*f));
  if (scripts.size() == 1) scripts.clear();
  return scripts;
}

// ---------------------------------------------------------------------------------------------
// Rendering: one gnuplot process per folder, several at once, each with a timeout.

namespace {

//! The executable `program` in the first non-empty PATH entry that has it.
std::optional<fs::path> find_on_path(std::string_view program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    if (!dir.empty()) {
      const fs::path candidate = fs::path(dir) / program;
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
        return candidate;
    }
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

bool non_empty_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0 && !ec;
}

//! `s` quoted for a POSIX shell when it needs it.
std::string shell_quote(const std::string& s) {
  const bool safe = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' ||
           c == '.' || c == '_' || c == '-' || c == '+' || c == ',' || c == ':';
  });
  if (safe) return s;
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

//! The last lines of gnuplot's output, trimmed for a message.
std::string tail(std::string s, std::size_t max_chars = 600) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    s.pop_back();
  std::size_t start = 0;
  while (start < s.size() && (s[start] == '\n' || s[start] == ' '))
    ++start;
  s.erase(0, start);
  if (s.size() > max_chars) s = "…" + s.substr(s.size() - max_chars);
  return s;
}

constexpr std::string_view kMade = "afsmc: made ";
constexpr std::string_view kFailed = "afsmc: failed ";

//! figures.gp: every figure of the folder in one session, each reporting how it went.
std::string driver_script(const std::vector<FigureScript>& scripts) {
  std::string s =
      "# afsmc: draws every figure of this folder in one gnuplot session (the data are read\n"
      "# once): gnuplot figures.gp  (stops at the first error; gnuplot < figures.gp goes on\n"
      "# past one, as afsmc runs it). Each figure is also its own script: gnuplot NAME.gp\n";
  for (const FigureScript& f : scripts) {
    if (!f.figure) continue;
    s += fmt::format(
        "reset errors\nload '{0}.gp'\n"
        "if (GPVAL_ERRNO == 0) {{ print '{1}{0}' }} else {{ print '{2}{0}: ', GPVAL_ERRMSG }}\n",
        f.name, kMade, kFailed);
  }
  return s;
}

double timeout_from_environment() {
  if (const char* v = std::getenv("AFSMC_GNUPLOT_TIMEOUT_S")) {
    char* end = nullptr;
    const double t = std::strtod(v, &end);
    if (end != v && *end == '\0' && std::isfinite(t) && t > 0) return t;
  }
  return 60.0;
}

}  // namespace

struct FigureRenderer::Job {
  FigureSet set;
  std::vector<std::string> figures;  // names, in order
  FigureReport report;
  pid_t pid = -1;
  int output_fd = -1;  // an unlinked temporary file: gnuplot's stdout and stderr
  Clock::time_point started;
  bool done = false;

  [[nodiscard]] fs::path shown() const { return set.shown.empty() ? set.dir : set.shown; }
};

FigureRenderer::FigureRenderer(RenderOptions options)
    : timeout_s_(options.timeout_s && *options.timeout_s > 0 ? *options.timeout_s
                                                             : timeout_from_environment()),
      processes_(options.processes > 0 ? options.processes
                                       : std::max(1U, std::thread::hardware_concurrency())),
      gnuplot_(find_on_path("gnuplot")) {}

FigureRenderer::~FigureRenderer() {
  for (Job* job : jobs_) {
    if (job->pid > 0) {
      ::kill(-job->pid, SIGKILL);
      int status = 0;
      while (::waitpid(job->pid, &status, 0) < 0 && errno == EINTR) {
      }
      std::error_code ec;
      for (const auto& name : job->figures) {
        if (std::find(job->report.made.begin(), job->report.made.end(), name) !=
            job->report.made.end())
          continue;
        fs::remove(job->set.dir / (name + ".png"), ec);
        fs::remove(job->set.dir / (name + ".svg"), ec);
      }
    }
    if (job->output_fd >= 0) ::close(job->output_fd);
    delete job;
  }
}

std::size_t FigureRenderer::add(FigureSet set) {
  std::error_code ec;
  fs::create_directories(set.dir, ec);
  if (ec)
    throw std::runtime_error(fmt::format("cannot create {}: {}", set.dir.string(), ec.message()));
  auto job = std::make_unique<Job>();
  for (const FigureScript& s : set.scripts) {
    const fs::path path = set.dir / (s.name + ".gp");
    write_file_atomically(path, s.text);
    job->report.scripts.push_back(path);
    if (s.figure) job->figures.push_back(s.name);
  }
  if (!job->figures.empty()) {
    const fs::path driver = set.dir / "figures.gp";
    write_file_atomically(driver, driver_script(set.scripts));
    job->report.scripts.push_back(driver);
  }
  // A stale image must not pass for this run's.
  for (const auto& name : job->figures) {
    fs::remove(set.dir / (name + ".png"), ec);
    fs::remove(set.dir / (name + ".svg"), ec);
  }
  job->set = std::move(set);
  job->report.gnuplot_found = gnuplot_.has_value();
  if (!gnuplot_ || job->figures.empty()) {
    const std::string dir = job->shown().string();
    job->report.message =
        job->figures.empty()
            ? std::string("no figure applies")
            : fmt::format(
                  "gnuplot was not found on PATH: wrote {} figure scripts to {} but no images. To "
                  "make the figures: apt-get install gnuplot-nox, then cd {} && gnuplot "
                  "figures.gp (or gnuplot NAME.gp for one)",
                  job->figures.size(), dir, shell_quote(dir));
    job->done = true;
  }
  jobs_.push_back(job.release());
  start_ready();
  return jobs_.size() - 1;
}

void FigureRenderer::start_ready() {
  (void)reap(false);
  unsigned running = 0;
  for (const Job* j : jobs_)
    if (j->pid > 0) ++running;
  for (Job* job : jobs_) {
    if (running >= processes_) return;
    if (job->done || job->pid > 0) continue;
    // Everything the child touches is prepared before fork: it calls only async-signal-safe
    // functions.
    const std::string dir = job->set.dir.string();
    const std::string exe = gnuplot_->string();
    char* const argv[] = {const_cast<char*>(exe.c_str()), nullptr};
    const int input = ::open((job->set.dir / "figures.gp").c_str(), O_RDONLY | O_CLOEXEC);
    std::FILE* tmp = std::tmpfile();
    const auto fail = [&](const std::string& why) {
      if (input >= 0) ::close(input);
      if (tmp) std::fclose(tmp);
      job->report.failed = job->figures;
      job->report.message =
          fmt::format("gnuplot could not be started for {}: {}", job->shown().string(), why);
      job->done = true;
    };
    if (input < 0 || tmp == nullptr) {
      fail(std::strerror(errno));
      continue;
    }
    const int output = ::dup(::fileno(tmp));
    std::fclose(tmp);  // the duplicate keeps the unlinked file
    if (output < 0) {
      fail(std::strerror(errno));
      continue;
    }
    ::fcntl(output, F_SETFD, FD_CLOEXEC);
    job->started = Clock::now();
    const pid_t pid = ::fork();
    if (pid < 0) {
      const int err = errno;
      ::close(output);
      fail(fmt::format("fork: {}", std::strerror(err)));
      ::close(input);
      continue;
    }
    if (pid == 0) {
      ::setpgid(0, 0);  // its own group: a timeout kills gnuplot and anything it started
      ::dup2(input, STDIN_FILENO);
      ::dup2(output, STDOUT_FILENO);
      ::dup2(output, STDERR_FILENO);
      if (::chdir(dir.c_str()) != 0) {
        constexpr char kMsg[] = "cannot enter the figures directory\n";
        [[maybe_unused]] const auto n = ::write(STDERR_FILENO, kMsg, sizeof kMsg - 1);
        ::_exit(126);
      }
      ::execv(exe.c_str(), argv);
      constexpr char kMsg[] = "cannot execute gnuplot\n";
      [[maybe_unused]] const auto n = ::write(STDERR_FILENO, kMsg, sizeof kMsg - 1);
      ::_exit(127);
    }
    ::setpgid(pid, pid);  // also here, so that a kill cannot race the child's own call
    ::close(input);
    job->pid = pid;
    job->output_fd = output;
    ++running;
  }
}

bool FigureRenderer::reap(bool block) {
  bool any = false;
  while (true) {
    bool running = false;
    const auto now = Clock::now();
    for (Job* job : jobs_) {
      if (job->pid <= 0) continue;
      int status = 0;
      const pid_t r = ::waitpid(job->pid, &status, WNOHANG);
      if (r == job->pid) {
        finish(*job, status, false);
        any = true;
        continue;
      }
      if (r < 0 && errno != EINTR) {
        finish(*job, 0, false);
        job->report.message += fmt::format(" (waitpid: {})", std::strerror(errno));
        any = true;
        continue;
      }
      if (std::chrono::duration<double>(now - job->started).count() > timeout_s_) {
        ::kill(-job->pid, SIGKILL);
        while (::waitpid(job->pid, &status, 0) < 0 && errno == EINTR) {
        }
        finish(*job, status, true);
        any = true;
        continue;
      }
      running = true;
    }
    if (!block || !running || any) return any;
    const timespec pause{0, 2'000'000};  // 2 ms
    ::nanosleep(&pause, nullptr);
  }
}

void FigureRenderer::finish(Job& job, int status, bool timed_out) {
  FigureReport& report = job.report;
  report.seconds = std::chrono::duration<double>(Clock::now() - job.started).count();
  report.timed_out = timed_out;
  job.pid = -1;
  job.done = true;
  std::string output;
  if (job.output_fd >= 0) {
    ::lseek(job.output_fd, 0, SEEK_SET);
    char buffer[8192];
    while (true) {
      const ssize_t n = ::read(job.output_fd, buffer, sizeof buffer);
      if (n > 0)
        output.append(buffer, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR)
        break;
    }
    ::close(job.output_fd);
    job.output_fd = -1;
  }
  // What gnuplot said of each figure: its "afsmc: made/failed NAME" line, and the output
  // before it (its errors).
  std::map<std::string, std::pair<bool, std::string>> said;
  std::size_t segment = 0;
  for (std::size_t pos = 0; pos < output.size();) {
    std::size_t end = output.find('\n', pos);
    if (end == std::string::npos) end = output.size();
    const std::string_view line(output.data() + pos, end - pos);
    for (const auto& [marker, ok] : {std::pair{kMade, true}, std::pair{kFailed, false}}) {
      if (!line.starts_with(marker)) continue;
      std::string rest(line.substr(marker.size()));
      const std::string name = ok ? rest : rest.substr(0, rest.find(':'));
      said[name] = {ok, output.substr(segment, pos - segment)};
      segment = end + 1;
    }
    pos = end + 1;
  }
  const std::string trailing = segment < output.size() ? output.substr(segment) : std::string();
  const bool exited = WIFEXITED(status) && !timed_out;
  std::string failures;
  std::error_code ec;
  for (const auto& name : job.figures) {
    const fs::path png = job.set.dir / (name + ".png");
    const fs::path svg = job.set.dir / (name + ".svg");
    const auto it = said.find(name);
    std::string why;
    if (it != said.end() && it->second.first) {
      if (non_empty_file(png) && non_empty_file(svg)) {
        report.images.push_back(png);
        report.images.push_back(svg);
        report.made.push_back(name);
        continue;
      }
      why = "gnuplot drew it but did not write both images";
    } else if (it != said.end()) {
      why = tail(it->second.second);
      if (why.empty()) why = "gnuplot failed";
    } else if (timed_out) {
      why = fmt::format("gnuplot was killed after the timeout of {} s", timeout_s_);
    } else if (!exited && WIFSIGNALED(status)) {
      why = fmt::format("gnuplot was killed by signal {}: {}", WTERMSIG(status), tail(trailing));
    } else {
      why = fmt::format("gnuplot stopped before drawing it (exit status {}): {}",
                        WIFEXITED(status) ? WEXITSTATUS(status) : -1, tail(trailing));
    }
    fs::remove(png, ec);
    fs::remove(svg, ec);
    report.failed.push_back(name);
    failures += fmt::format("\n  {}.gp: {}", name, why);
  }
  report.message = fmt::format("made {} of {} figures (PNG and SVG) in {}", report.made.size(),
                               job.figures.size(), job.shown().string());
  if (!report.made.empty()) report.message += fmt::format(": {}", fmt::join(report.made, ", "));
  if (timed_out)
    report.message += fmt::format(
        "; gnuplot timed out after {} s and was killed (AFSMC_GNUPLOT_TIMEOUT_S)", timeout_s_);
  if (!failures.empty())
    report.message +=
        fmt::format("; gnuplot failed for {}:{}", fmt::join(report.failed, ", "), failures);
}

std::vector<FigureReport> FigureRenderer::wait() {
  while (true) {
    start_ready();
    const bool pending =
        std::any_of(jobs_.begin(), jobs_.end(), [](const Job* j) { return !j->done; });
    if (!pending) break;
    (void)reap(true);
  }
  std::vector<FigureReport> reports;
  for (Job* job : jobs_) {
    reports.push_back(std::move(job->report));
    delete job;
  }
  jobs_.clear();
  return reports;
}

std::string figure_summary(const std::vector<FigureReport>& reports, double seconds) {
  std::size_t made = 0, total = 0;
  bool found = true;
  for (const FigureReport& r : reports) {
    made += r.made.size();
    total += r.made.size() + r.failed.size();
    found = found && r.gnuplot_found;
  }
  std::string s;
  if (!found && made == 0) {
    for (const FigureReport& r : reports)
      if (!r.message.empty())
        return r.message + (reports.size() > 1 ? " (and the same for the other folders)" : "");
  }
  s = fmt::format("{} of {} figures (PNG and SVG) in {} folder{}, {:.1f} s", made, total,
                  reports.size(), reports.size() == 1 ? "" : "s", seconds);
  for (const FigureReport& r : reports)
    if (!r.failed.empty() || !r.gnuplot_found) s += "\n" + r.message;
  return s;
}

FigureSet run_figure_set(const fs::path& run_dir, const std::vector<std::string>& columns,
                         const FigureOptions& options) {
  const fs::path data = run_dir / "trajectory.csv";
  std::error_code ec;
  if (!fs::is_regular_file(data, ec))
    throw std::runtime_error(fmt::format("cannot make figures: {} does not exist", data.string()));
  return {run_dir / "figures", figure_scripts(columns, options), {}};
}

FigureReport write_run_figures(const fs::path& run_dir, const std::vector<std::string>& columns,
                               const FigureOptions& options, RenderOptions render) {
  FigureSet set = run_figure_set(run_dir, columns, options);
  if (set.scripts.empty()) {
    FigureReport report;
    report.gnuplot_found = find_on_path("gnuplot").has_value();
    report.message = "no figure applies to the trajectory's columns";
    return report;
  }
  FigureRenderer renderer(render);
  renderer.add(std::move(set));
  return std::move(renderer.wait().front());
}

FigureReport render_figure_scripts(const fs::path& dir, const std::vector<FigureScript>& scripts,
                                   RenderOptions render) {
  FigureRenderer renderer(render);
  renderer.add({dir, scripts, {}});
  return std::move(renderer.wait().front());
}

}  // namespace afsmc::io
