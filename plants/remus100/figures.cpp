// The REMUS 100's figures (its hooks Remus100Plant::run_figures and overlay_plan): those of the
// paper, Figs. 2–11, and more; compiled with the figures (src/plot, afsmc::plot), whose kit they
// draw with.

#include "afsmc_io/figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "figure_kit.hpp"
#include "gnuplot_script.hpp"
#include "plants/remus100/plant.hpp"

namespace afsmc::plants::remus100 {

using io::band_curve;
using io::col;
using io::common_script;
using io::deg_of;
using io::element;
using io::figure_header;
using io::FigureOptions;
using io::FigureScript;
using io::Fin;
using io::fin_figure;
using io::heading_text;
using io::kLine;
using io::kMeasured;
using io::kReference;
using io::limit_elements;
using io::plot_command;
using io::reference_of;
using io::reference_suffix;
using io::Series;
using io::SeriesPlan;
using io::spectrum_figure;
using io::time_figure;
using io::TimeCurve;
namespace gp = io::gp;

namespace {

//! Its fins: the stern planes (depth) and the rudders (heading).
const std::vector<Fin>& remus_fins() {
  static const std::vector<Fin> fins{
      {"delta_s", "delta_s_cmd", "δ_s", "δ_{s,c}", "stern planes", "stern_planes",
       "stern-plane deflection, actual and commanded (paper Figs. 5, 9)"},
      {"delta_r", "delta_r_cmd", "δ_r", "δ_{r,c}", "rudders", "rudders",
       "rudder deflection, actual and commanded (paper Figs. 6, 10)"},
  };
  return fins;
}

//! Channel c's sliding band Φ (NaN: none).
double band(const FigureOptions& o, std::size_t c) {
  return c < o.channels.size() ? o.channels[c].band : std::numeric_limits<double>::quiet_NaN();
}

//! Channel c's law (its columns by role); none when the run has no such channel.
const sim::LawSummary& law_of(const FigureOptions& o, std::size_t c) {
  static const sim::LawSummary kNone;
  return c < o.channels.size() ? o.channels[c].law : kNone;
}

//! The fins' amplitude limit (that of the first channel's: both fins share it), for common.gp.
std::string fin_limit(const FigureOptions& o) {
  return fmt::format("afsmc_fin_limit = {}  # the fins' amplitude limit [°]; NaN: none drawn\n",
                     io::limit_value(o.channels.empty() ? std::numeric_limits<double>::infinity()
                                                        : o.channels.front().spec.actuator_limit,
                                     true));
}

//! The series of its figures: depth and heading with their references, the fins, the path, the
//! current, the law's columns and the attitude, the singletons of each channel.
SeriesPlan plan_series(const std::vector<std::string>& columns, const FigureOptions& o) {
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
  plan.add_group(io::actuator_series(columns, remus_fins()));
  if (has("x") && has("y") && has("z")) {
    std::vector<Series> path{{"path_x", "(column(\"x\"))", "north x [m]"},
                             {"path_y", "(column(\"y\"))", "east y [m]"},
                             {"path_z", "(column(\"z\"))", "depth z [m]"}};
    if (has("z_ref")) path.push_back({"path_z_ref", "(column(\"z_ref\"))", "reference z_d [m]"});
    plan.add_group(std::move(path));
  }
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
  for (const auto role :
       {&sim::LawSummary::sliding, &sim::LawSummary::lyapunov, &sim::LawSummary::switching_gain})
    for (std::size_t c = 0; c < 2; ++c) {
      const std::string& name = law_of(o, c).*role;
      if (!name.empty() && has(name.c_str()))
        law.push_back({name, fmt::format("({})", col(name)), name});
    }
  for (const char* c : {"phi", "theta"})
    if (has(c)) law.push_back({c, deg_of(c), fmt::format("{} [°]", c)});
  plan.add_group(std::move(law));
  for (std::size_t channel = 0; channel < 2; ++channel) {
    std::vector<Series> group;
    for (const std::string& c : law_of(o, channel).singletons) {
      if (!has(c.c_str())) continue;
      group.push_back({c, fmt::format("({})", col(c)), c});
      if (group.size() == SeriesPlan::kPerBlock) plan.add_group(std::exchange(group, {}));
    }
    plan.add_group(std::move(group));
  }
  return plan;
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

//! The y range of a depth panel: depth downwards, from the surface (or the shallowest depth
//! above it, a broach shown) to 5 % below the deepest of z and z_d; `indent` prefixes each line.
std::string depth_range(const SeriesPlan& plan, std::string_view indent) {
  std::string s;
  bool first = true;
  for (const char* key : {"z", "z_ref"}) {
    if (!plan.has(key)) continue;
    s += fmt::format("{0}stats {1} using {2} nooutput\n", indent, plan.block_of(key),
                     plan.column(key));
    s += first ? fmt::format("{0}afsmc_deep = STATS_max\n{0}afsmc_top = STATS_min\n", indent)
               : fmt::format(
                     "{0}afsmc_deep = STATS_max > afsmc_deep ? STATS_max : afsmc_deep\n"
                     "{0}afsmc_top = STATS_min < afsmc_top ? STATS_min : afsmc_top\n",
                     indent);
    first = false;
  }
  if (first) return fmt::format("{}set yrange [*:*] reverse\n", indent);
  // [deep:shallow]: gnuplot ignores `reverse` on an explicit range.
  return s + fmt::format(
                 "{0}afsmc_top = afsmc_top < 0 ? afsmc_top : 0\n"
                 "{0}afsmc_deep = afsmc_deep > afsmc_top ? afsmc_deep : afsmc_top + 1\n"
                 "{0}set yrange [afsmc_deep + 0.05*(afsmc_deep - afsmc_top):afsmc_top]\n",
                 indent);
}

std::optional<FigureScript> plan_view_figure(const SeriesPlan& plan, const FigureOptions& o) {
  if (!plan.has("path_x")) return std::nullopt;
  const std::string data = plan.block_of("path_x");
  const std::string xy = fmt::format("{}:{}", plan.column("path_y"), plan.column("path_x"));
  std::string s = figure_header("plan_view", "the path seen from above: north up, east right");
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
  std::string s =
      figure_header("trajectory_3d", "the path in the earth frame, NED (paper Fig. 11)");
  s += fmt::format(
      "set title {0} noenhanced\n"
      "set xlabel 'north x [m]' rotate parallel offset 0, -0.5\n"
      "set ylabel 'east y [m]' rotate parallel offset 0, -0.5\n"
      "set zlabel 'depth z [m]' rotate parallel\n"
      "# Tight ranges; depth grows downwards from the surface (or the path's shallowest point\n"
      "# above it) to a floor below the path and the reference depth, a whole number of tics;\n"
      "# the ground track (grey) on the floor of the box.\n"
      "# (Every stats before the ranges are set: a one-column stats honours the xrange.)\n"
      "stats {1} using {4} nooutput\n"
      "afsmc_z_top = STATS_min < 0 ? STATS_min : 0\n"
      "afsmc_z_deep = STATS_max\n"
      "{5}"
      "stats {1} using {2}:{3} nooutput\n"
      "set xrange [STATS_min_x:STATS_max_x]\nset yrange [STATS_min_y:STATS_max_y]\n"
      "afsmc_z_tic = afsmc_z_deep - afsmc_z_top > 20 ? 5 : (afsmc_z_deep - afsmc_z_top > 5 ? 2 : "
      "1)\n"
      "afsmc_z_floor = afsmc_z_tic*ceil(1.05*afsmc_z_deep/afsmc_z_tic + 1e-9)\n"
      "set ztics afsmc_z_tic\n"
      "# [deep:shallow]: gnuplot ignores `reverse` on an explicit range\n"
      "set zrange [afsmc_z_floor:afsmc_z_top]\n"
      "set xyplane at afsmc_z_floor\n"
      "set view 62, 35, 1, 1.15\n"
      "set grid xtics ytics ztics\n"
      "set key at screen 0.97, screen 0.86 right top vertical samplen 3\n"
      "set title offset 0, -1.5\n"
      "set lmargin 0\nset rmargin 0\nset tmargin 0\nset bmargin 0\n",
      gp::quote(heading_text(o, "path in the earth frame (north, east, depth)")), data, cx, cy, cz,
      plan.has("path_z_ref")
          ? fmt::format("stats {} using {} nooutput\n"
                        "afsmc_z_deep = STATS_max > afsmc_z_deep ? STATS_max : afsmc_z_deep\n",
                        data, plan.column("path_z_ref"))
          : std::string());
  const std::string xyz = fmt::format("{}:{}:{}", cx, cy, cz);
  std::vector<std::string> curves{
      element(fmt::format("{} using {}:{}:(afsmc_z_floor)", data, cx, cy),
              "with lines lw 1.5 lc rgb '#b0b0b0'", "ground track")};
  // The reference depth under the path, at its north and east: drawn before the path.
  if (plan.has("path_z_ref"))
    curves.push_back(
        element(fmt::format("{} using {}:{}:{}", data, cx, cy, plan.column("path_z_ref")),
                kReference, "reference depth z_d"));
  curves.push_back(element(fmt::format("{} using {}", data, xyz), "with lines ls 1", "path"));
  curves.push_back(element(fmt::format("{} every ::0::0 using {}", data, xyz),
                           "with points pt 7 ps 1.6 lc rgb '#2ca02c'", "start"));
  s += gp::single_output("trajectory_3d", plot_command(curves, "splot"));
  return FigureScript{"trajectory_3d", std::move(s)};
}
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
       depth_range(plan, "  "),
       {{"z_ref", kReference, "z_d"}, {"z", kMeasured, "z"}}},
      {"heading ψ [°]" + reference_suffix(reference_of(o, 1)),
       "",
       {{"psi_ref", kReference, "ψ_d"}, {"psi", kMeasured, "ψ"}}},
      {"stern planes δ_s [°]", "", {{"delta_s", "with lines ls 1 lw 1", "δ_s"}}, true},
      {"rudders δ_r [°]", "", {{"delta_r", "with lines ls 1 lw 1", "δ_r"}}, true},
      {"sliding variables s [rad/s]",
       "set xzeroaxis lt -1 lw 0.5\n",
       {{law_of(o, 0).sliding, kLine, "pitch"}, {law_of(o, 1).sliding, kLine, "yaw"}}},
      {"switching gains κ̂ [rad]",
       "",
       {{law_of(o, 0).switching_gain, kLine, "κ̂ pitch"},
        {law_of(o, 1).switching_gain, kLine, "κ̂ yaw"}}},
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
        "  set key at graph 0.98, graph 0.96 top right horizontal samplen 2 spacing 1 width 0 "
        "opaque box lc rgb '#bbbbbb' font ',10'\n"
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
  std::string s = figure_header("summary", "the run at a glance: six panels");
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
}  // namespace

std::vector<io::FigureScript> Remus100Plant::run_figures(const std::vector<std::string>& columns,
                                                         const io::FigureOptions& options) {
  const SeriesPlan plan = plan_series(columns, options);
  std::vector<FigureScript> scripts;
  if (plan.blocks().empty()) return scripts;
  const FigureOptions& o = options;
  std::vector<std::optional<FigureScript>> figures;
  figures.push_back(
      time_figure(plan, "depth", "depth and its reference (paper Figs. 3, 7)",
                  heading_text(o, "depth z" + reference_suffix(reference_of(o, 0))),
                  "depth z [m] (positive down)", depth_range(plan, ""),
                  {{"z_ref", kReference, "reference z_d"}, {"z", kMeasured, "depth z"}}));
  figures.push_back(time_figure(
      plan, "heading", "heading and its reference (paper Figs. 4, 8), unwrapped at ±180°",
      heading_text(o, "heading ψ" + reference_suffix(reference_of(o, 1))), "heading ψ [°]", "",
      {{"psi_ref", kReference, "reference ψ_d"}, {"psi", kMeasured, "heading ψ"}}));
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
                                {{law_of(o, 0).sliding, kLine, "pitch (depth), Eq. (80)"},
                                 {law_of(o, 1).sliding, kLine, "yaw (heading), Eq. (86)"}}));
  {
    // Vₛ = ½s² on a log scale, with ½Φ² of each channel's band: where the run slides.
    const auto source = [&](std::size_t c) {
      return c < o.channels.size() ? std::string_view(o.channels[c].band_source)
                                   : std::string_view();
    };
    const bool same = band(o, 0) == band(o, 1) && source(0) == source(1);
    std::vector<std::string> bands;
    for (const std::size_t c : {0U, 1U}) {
      const double phi = band(o, c);
      if (!(std::isfinite(phi) && phi > 0.0) || (same && c == 1)) continue;
      bands.push_back(band_curve(phi, source(c),
                                 same     ? "#333333"
                                 : c == 0 ? "#1f77b4"
                                          : "#ff7f0e",
                                 same ? "" : (c == 0 ? "pitch" : "yaw")));
    }
    figures.push_back(time_figure(
        plan, "lyapunov",
        "Vₛ = ½s², the measurable part of the Lyapunov function Eq. (57); dashed: ½Φ² of the "
        "band",
        heading_text(o, "Lyapunov Vₛ = ½s²"), "Vₛ = ½s² [rad²/s²] (log scale)", io::kLyapunovAxis,
        {{law_of(o, 0).lyapunov, kLine, "pitch (depth)"},
         {law_of(o, 1).lyapunov, kLine, "yaw (heading)"}},
        bands));
  }
  figures.push_back(time_figure(plan, "adaptive_gains", "adapted switching gains κ̂, Eq. (56)",
                                heading_text(o, "adapted switching gains κ̂"),
                                "switching gain κ̂ [rad]", "",
                                {{law_of(o, 0).switching_gain, kLine, "κ̂ pitch (depth)"},
                                 {law_of(o, 1).switching_gain, kLine, "κ̂ yaw (heading)"}}));
  for (std::size_t c = 0; c < 2; ++c) {
    const char* channel = c == 0 ? "pitch" : "yaw";
    std::vector<TimeCurve> curves;
    const std::vector<std::string>& singletons = law_of(o, c).singletons;
    for (std::size_t k = 0; k < singletons.size(); ++k)
      curves.push_back({singletons[k], kLine, fmt::format("b̂_{{{}}}", k + 1)});
    const std::string figure = fmt::format("singletons_{}", channel);
    const std::string which =
        std::string_view(channel) == "pitch" ? "pitch (depth)" : "yaw (heading)";
    figures.push_back(time_figure(
        plan, figure, fmt::format("adapted fuzzy singletons B̂ of the {} channel, Eq. (54)", which),
        heading_text(o, fmt::format("fuzzy singletons B̂, {} channel", which)),
        fmt::format("singletons b̂_k, {} [rad]", channel), "set xzeroaxis lt -1 lw 0.5\n", curves));
  }
  figures.push_back(time_figure(
      plan, "attitude", "roll and pitch angles", heading_text(o, "roll and pitch"), "angle [°]",
      "set xzeroaxis lt -1 lw 0.5\n", {{"phi", kLine, "roll φ"}, {"theta", kLine, "pitch θ"}}));
  figures.push_back(spectrum_figure(o, remus_fins(), "fin_spectrum"));
  figures.push_back(summary_figure(plan, o));
  scripts.push_back({"common", common_script(plan, o, remus_fins(), fin_limit(o)), false});
  for (auto& f : figures)
    if (f) scripts.push_back(std::move(*f));
  if (scripts.size() == 1) scripts.clear();
  return scripts;
}

io::OverlayPlan Remus100Plant::overlay_plan(const io::FigureOptions& options) {
  io::OverlayPlan p;
  p.columns_doc =
      "1 t [s], 2 z [m], 3 z_ref [m], 4 heading psi unwrapped [deg],\n"
      "# 5 psi_ref at its angle nearest psi [deg], 6 delta_s [deg], 7 delta_r [deg]";
  p.using_expr =
      "(column(\"t\")):(column(\"z\")):(column(\"z_ref\")):(afsmc_psi = "
      "unwrap(column(\"psi\")), deg(afsmc_psi)):(deg(afsmc_psi + ssa(column(\"psi_ref\") - "
      "column(\"psi\")))):(deg(column(\"delta_s\"))):(deg(column(\"delta_r\")))";
  p.limits = fin_limit(options);
  const auto said = [&](std::size_t c) {  // channel c's reference in words
    return c < options.references.size() ? options.references[c] : std::string();
  };
  p.overlays = {
      {"depth", "depth z", said(0), "z [m]", 2, 3, true, false},
      {"heading", "heading ψ", said(1), "ψ [°]", 4, 5, false, false},
      {"stern_planes", "stern planes", "", "δ_s [°]", 6, 0, false, true},
      {"rudders", "rudders", "", "δ_r [°]", 7, 0, false, true},
  };
  p.measured = "vehicle";
  return p;
}

}  // namespace afsmc::plants::remus100
