#include "figure_kit.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "afsmc/math/angle.hpp"
#include "afsmc_io/metric_fields.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "gnuplot_script.hpp"

namespace afsmc::io {

void SeriesPlan::add_group(std::vector<Series> group) {
  if (group.empty()) return;
  if (blocks_.empty() || blocks_.back().size() + group.size() > kPerBlock) blocks_.emplace_back();
  for (Series& s : group) {
    where_[s.key] = {static_cast<int>(blocks_.size()), static_cast<int>(blocks_.back().size()) + 2};
    blocks_.back().push_back(std::move(s));
  }
}

std::string SeriesPlan::vs_time(const std::string& key) const {
  const Location l = at(key);
  return fmt::format("$series{} using 1:{}", l.block, l.column);
}

std::string SeriesPlan::block_of(const std::string& key) const {
  return fmt::format("$series{}", at(key).block);
}

std::string axis_label(PlantId plant, std::string_view key) {
  const KeyWords w = key_words(plant, key);
  return w.unit.empty() || w.unit == "1" ? w.words
                                         : fmt::format("{} [{}]", w.words, printed_unit(w.unit));
}

std::string printed_unit(std::string_view unit) {
  std::string out;
  for (std::size_t i = 0; i < unit.size();) {
    if (unit.substr(i, 3) == "deg") {
      out += "°";
      i += 3;
    } else {
      out += unit[i++];
    }
  }
  return out;
}

sim::ColumnInfo column_words(const FigureOptions& o, const std::string& column) {
  for (const sim::ColumnInfo& i : o.columns)
    if (i.name == column) return i;
  return {column, column, column, ""};
}

namespace {
//! A fin's column in the unit the figure shows it in, for `using`: (deg(column("X"))) or
//! (column("X")).
std::string shown_value(const Fin& f, std::string_view column) {
  return f.degrees ? deg_of(column) : "(" + col(column) + ")";
}

}  // namespace

std::vector<Series> actuator_series(const std::vector<std::string>& columns,
                                    const std::vector<Fin>& fins) {
  const auto has = [&](const std::string& name) {
    return std::find(columns.begin(), columns.end(), name) != columns.end();
  };
  std::vector<Series> series;
  for (const Fin& f : fins) {
    const auto value = [&](const std::string& c) { return shown_value(f, c); };
    if (has(f.actual))
      series.push_back({f.actual, value(f.actual), fmt::format("{} [{}]", f.actual, f.unit)});
    if (has(f.command))
      series.push_back(
          {f.command,
           !has(f.actual) ? value(f.command)
           : f.degrees
               ? fmt::format("(differs({}, {}))", col(f.command), col(f.actual))
               : fmt::format("(differs_by({}, {}, {}))", col(f.command), col(f.actual), f.limit),
           fmt::format("{} where it differs from {} visibly, else NaN [{}]", f.command, f.actual,
                       f.unit)});
  }
  return series;
}

std::string col(std::string_view name) {
  return fmt::format("column(\"{}\")", name);
}
std::string deg_of(std::string_view name) {
  return fmt::format("(deg({}))", col(name));
}

// The figures.

//! "TITLE: what" (or "what"), for a noenhanced title.
std::string heading_text(const FigureOptions& o, std::string_view what) {
  return o.title.empty() ? std::string(what) : fmt::format("{}: {}", o.title, what);
}

std::string figure_header(std::string_view name, std::string_view caption) {
  return fmt::format(
      "# afsmc figure '{0}': {1}.\n"
      "# Written by afsmc (edit freely to restyle). Run from this directory: gnuplot {0}.gp\n"
      "# writes {0}.png and {0}.svg; gnuplot figures.gp draws every figure of the folder.\n"
      "reset\n"
      "load 'common.gp'\n",
      name, caption);
}

namespace {
//! The common settings of a plot against time.
constexpr const char* kTimeAxis =
    "set xlabel 'time t [s]'\n"
    "set autoscale xfix\n"
    "set offsets 0, 0, graph 0.04, graph 0.04\n";

}  // namespace

std::string element(std::string_view data, std::string_view style, std::string_view title) {
  return fmt::format("{} {} {}", data, style,
                     title.empty() ? std::string("notitle") : "title " + gp::quote(title));
}

std::string plot_command(const std::vector<std::string>& elements, std::string_view verb) {
  return fmt::format("{} {}", verb, fmt::join(elements, ", \\\n     "));
}

//! Channel c's reference in words, empty when unsaid.
std::string_view reference_of(const FigureOptions& o, std::size_t c) {
  return c < o.references.size() ? std::string_view(o.references[c]) : std::string_view();
}

std::string reference_suffix(std::string_view reference) {
  return reference.empty() ? std::string() : fmt::format(", reference {}", reference);
}

std::optional<FigureScript> time_figure(const SeriesPlan& plan, std::string_view name,
                                        std::string_view caption, std::string_view title,
                                        std::string_view ylabel, std::string_view settings,
                                        const std::vector<TimeCurve>& curves,
                                        const std::vector<std::string>& extra) {
  std::vector<std::string> elements;
  for (const TimeCurve& c : curves)
    if (plan.has(c.key)) elements.push_back(element(plan.vs_time(c.key), c.style, c.title));
  if (elements.empty()) return std::nullopt;
  elements.insert(elements.end(), extra.begin(), extra.end());
  std::string s = figure_header(name, caption);
  s += fmt::format("set title {} noenhanced\nset ylabel {}\n{}{}", gp::quote(title),
                   gp::quote(ylabel), kTimeAxis, settings);
  s += gp::single_output(name, plot_command(elements));
  return FigureScript{std::string(name), std::move(s)};
}

std::string band_curve(double band, std::string_view source, std::string_view colour,
                       std::string_view channel) {
  const std::string what = source == "boundary_layer" ? "the boundary layer"
                           : source == "dead_zone"    ? "the dead zone"
                                                      : "the diagnostics' band (the law has none)";
  return element(gp::number(0.5 * band * band),
                 fmt::format("with lines lc rgb '{}' dt (12, 6) lw 1.5", colour),
                 fmt::format("½Φ²{}, Φ = {} of {}",
                             channel.empty() ? std::string() : " " + std::string(channel),
                             gp::number(band), what));
}

//! The limit lines of a fin panel (nothing when there is no limit): `limit` its gnuplot variable.
std::string limit_elements(bool titled, std::string_view limit, std::string_view unit) {
  return fmt::format(
      "{0} with lines ls 4 {1}, -{0} with lines ls 4 notitle", limit,
      titled ? fmt::format("title sprintf('limit ±%.4g{}', {})",
                           unit == "°" ? std::string("°") : " " + std::string(unit), limit)
             : std::string("notitle"));
}

//! A period in words: "10 ms", "0.1 s".
std::string period_words(double seconds) {
  return seconds < 1.0 ? fmt::format("{:.4g} ms", seconds * 1e3) : fmt::format("{:.4g} s", seconds);
}

std::optional<FigureScript> fin_figure(const SeriesPlan& plan, const Fin& f,
                                       const FigureOptions& o) {
  if (!plan.has(f.actual) && !plan.has(f.command)) return std::nullopt;
  std::string s = figure_header(f.figure, f.caption);
  const std::string ylabel = fmt::format("{} {} [{}]", f.name, f.symbol, f.unit);
  s += fmt::format(
      "has_limit = {1} == {1}\n"
      "# fixed y range with the limits inside; autoscaled without a limit\n"
      "if (has_limit) {{ set yrange [-1.18*{1}:1.18*{1}] }}\n"
      "set ylabel {0}\n"
      "set xzeroaxis lt -1 lw 0.5\n",
      gp::quote(ylabel), f.limit);
  const FigureOptions::Zoom* zoom = plan.has(f.actual) ? o.zoom(f.actual) : nullptr;
  // An actuator that is its command held shows the command's only difference from it, the
  // one-sample skew of logging the command of t_k beside the position it reached at t_k: none.
  const bool command_differs = zoom == nullptr || !zoom->follows;
  std::string body;
  // The whole run, with the zoomed window shaded.
  body += fmt::format(
      "  set multiplot\n"
      "  set lmargin at screen {0}\n  set rmargin at screen {1}\n"
      "  set tmargin at screen {2}\n  set bmargin at screen {3}\n"
      "  set title {4} noenhanced\n"
      "  {5}\n  set autoscale xfix\n",
      gp::kLeft, gp::kRight, gp::kTop, zoom ? "0.55" : gp::number(gp::kBottom),
      gp::quote(heading_text(o, command_differs ? fmt::format("{}, actual and commanded", f.name)
                                                : fmt::format("{} (as logged)", f.name))),
      zoom ? "unset xlabel" : "set xlabel 'time t [s]'");
  if (zoom)
    body += fmt::format(
        "  set object 1 rect from afsmc_zoom_{0}_from, graph 0 to afsmc_zoom_{0}_to, graph 1 "
        "behind fc rgb '#ececec' fs solid 1.0 noborder\n",
        f.actual);
  // The command first, the actual drawn over it: the line is never hidden under the points.
  std::vector<std::string> full;
  if (plan.has(f.command) && command_differs)
    full.push_back(element(plan.vs_time(f.command), "with points ls 3",
                           fmt::format("command {} (where it differs)", f.command_symbol)));
  if (plan.has(f.actual))
    full.push_back(element(plan.vs_time(f.actual), "with lines ls 1 lw 1",
                           fmt::format("actual {}", f.symbol)));
  // The limit lines last: over the data that rides on them.
  body += "  if (has_limit) {\n    " + plot_command(full) + ", \\\n     " +
          limit_elements(true, f.limit, f.unit) + "\n  } else {\n    " + plot_command(full) +
          "\n  }\n";
  if (zoom) {
    const std::string period = period_words(zoom->control_period);
    const std::string data = "'../actuator_window.csv' using (column(\"t_" + f.actual + "\")):";
    body += fmt::format(
        "  unset object 1\n"
        "  # The zoom, from ../actuator_window.csv: {1} over the last {0} control periods, at the\n"
        "  # control rate.\n"
        "  set tmargin at screen 0.40\n  set bmargin at screen {2}\n"
        "  set xlabel 'time t [s]'\n  set title offset 0, 0\n"
        "  set title sprintf('zoom: the last {0} control periods of {3}, %.6g–%.6g s{4}', "
        "afsmc_zoom_{1}_from, afsmc_zoom_{1}_to)\n"
        "  set xrange [afsmc_zoom_{1}_from:afsmc_zoom_{1}_to]\n"
        "  set yrange [afsmc_zoom_{1}_lo:afsmc_zoom_{1}_hi]\n"
        "  set datafile separator ','\n  set datafile columnheaders\n",
        zoom->periods, f.actual, gp::kBottom, period, zoom->moves ? "" : " (it does not move)");
    std::vector<std::string> window;
    if (zoom->follows) {
      window.push_back(element(data + shown_value(f, f.command), "with steps ls 1 lw 1.5",
                               fmt::format("{} = its command, held over each period", f.symbol)));
    } else {
      window.push_back(element(data + shown_value(f, f.command), "with steps ls 3 lw 1.2",
                               fmt::format("command {}, held", f.command_symbol)));
      window.push_back(element(data + shown_value(f, f.actual),
                               "with linespoints ls 1 lw 1.5 pt 7 ps 0.4",
                               fmt::format("actual {}, every {}", f.symbol, period)));
    }
    body += "  if (has_limit) {\n    " + plot_command(window) + ", \\\n     " +
            limit_elements(false, f.limit, f.unit) + "\n  } else {\n    " + plot_command(window) +
            "\n  }\n"
            "  set datafile separator whitespace\n  set datafile nocolumnheaders\n";
  }
  body += "  unset multiplot\n";
  s += gp::multi_output(f.figure, body);
  return FigureScript{f.figure, std::move(s)};
}

//! The power spectral density of every channel's actual actuator, log–log, from ../spectrum.csv,
//! with the band edges of metrics.json's spectrum tables.
std::optional<FigureScript> spectrum_figure(const FigureOptions& o, const std::vector<Fin>& fins,
                                            const std::string& name) {
  if (o.spectrum.empty()) return std::nullopt;
  // One unit on the axis when the curves share it; else each curve's in its title.
  const bool one_unit = std::all_of(o.spectrum.begin(), o.spectrum.end(), [&](const auto& c) {
    return c.unit == o.spectrum.front().unit;
  });
  std::string s = figure_header(name, "power spectral density of the actual actuators");
  s += "set datafile separator ','\nset datafile columnheaders\n"
       "set logscale xy\nset format y '10^{%T}'\nset format x '%g'\nset autoscale xfix\n"
       "set grid xtics ytics mxtics lc rgb '#dddddd'\n"
       "set xlabel 'frequency f [Hz]'\n"
       "set ylabel " +
       gp::quote(one_unit ? fmt::format("power spectral density [{}] (log scale)",
                                        o.spectrum.front().unit)
                          : std::string("power spectral density (log scale)")) +
       "\n";
  for (double edge : kSpectrumBandEdgesHz)
    s += fmt::format(
        "set arrow from {0}, graph 0 to {0}, graph 1 nohead lc rgb '#555555' dt (6, 4) lw 1.5 "
        "front\n",
        gp::number(edge));
  s += fmt::format("set title {} noenhanced\n",
                   gp::quote(heading_text(o, "actuator spectra, " + o.spectrum_note)));
  std::vector<std::string> elements;
  for (std::size_t i = 0; i < o.spectrum.size(); ++i) {
    std::string title = o.spectrum[i].title;
    for (const Fin& f : fins)
      if (f.actual == o.spectrum[i].actuator) title = fmt::format("{} {}", f.name, f.symbol);
    if (!one_unit) title += " [" + o.spectrum[i].unit + "]";
    elements.push_back(element(
        fmt::format(R"('../spectrum.csv' using 1:(column("{0}") > 0 ? column("{0}") : NaN))",
                    o.spectrum[i].column),
        fmt::format("with lines lt {} lw 1.5", i == 0 ? 1 : 4), title));
  }
  elements.push_back(element("NaN", "with lines lc rgb '#555555' dt (6, 4) lw 1.5", "band edges"));
  s += gp::single_output(name, plot_command(elements));
  return FigureScript{name, std::move(s)};
}

std::string common_script(const SeriesPlan& plan, const FigureOptions& options,
                          const std::vector<Fin>& fins, std::string_view limits) {
  std::string s =
      "# afsmc run figures: what every figure script of this folder loads first. The look\n"
      "# (fonts, colours, the same plot area in every figure), then the series the figures\n"
      "# plot, read from ../trajectory.csv by column name into datablocks ($series1, ...), in\n"
      "# the units shown (angles in degrees), once per gnuplot session (figures.gp draws every\n"
      "# figure in one session). Edit a series here and every figure follows.\n";
  s += gp::style();
  s += limits;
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
  // The zoomed window of each fin, from ../actuator_window.csv.
  for (const Fin& f : fins) {
    const FigureOptions::Zoom* zoom = plan.has(f.actual) ? options.zoom(f.actual) : nullptr;
    if (zoom == nullptr) continue;
    // Its y range: the samples' (actual and command), within ±1.18 × the limit, at least 2 % of
    // it, padded.
    s += fmt::format(
        "  # {0}: its last {1} control periods (the zoom of {2}.gp), the values' range\n"
        "  stats '../actuator_window.csv' using (column(\"t_{0}\")) nooutput\n"
        "  afsmc_zoom_{0}_from = STATS_min\n  afsmc_zoom_{0}_to = STATS_max\n"
        "  stats '../actuator_window.csv' using {3} nooutput\n"
        "  afsmc_lo = STATS_min\n  afsmc_hi = STATS_max\n"
        "  stats '../actuator_window.csv' using {4} nooutput\n"
        "  afsmc_lo = STATS_min < afsmc_lo ? STATS_min : afsmc_lo\n"
        "  afsmc_hi = STATS_max > afsmc_hi ? STATS_max : afsmc_hi\n"
        "  if ({5} == {5}) {{\n"
        "    afsmc_lo = afsmc_lo < -1.18*{5} ? -1.18*{5} : afsmc_lo\n"
        "    afsmc_hi = afsmc_hi > 1.18*{5} ? 1.18*{5} : afsmc_hi\n"
        "    # at least 2 % of the limit: a motion far below it shows as the flat line it is\n"
        "    afsmc_mid = (afsmc_lo + afsmc_hi)/2\n"
        "    if (afsmc_hi - afsmc_lo < 0.02*{5}) {{ afsmc_lo = afsmc_mid - 0.01*{5}; "
        "afsmc_hi = afsmc_mid + 0.01*{5} }}\n"
        "  }}\n"
        "  afsmc_pad = afsmc_hi > afsmc_lo ? 0.08*(afsmc_hi - afsmc_lo) : "
        "(abs(afsmc_lo) > 0 ? 0.05*abs(afsmc_lo) : 1)\n"
        "  afsmc_zoom_{0}_lo = afsmc_lo - afsmc_pad\n  afsmc_zoom_{0}_hi = afsmc_hi + afsmc_pad\n",
        f.actual, zoom->periods, f.figure, shown_value(f, f.actual), shown_value(f, f.command),
        f.limit);
  }
  // The datablocks are whitespace-separated and have no header line.
  s += "  set datafile separator whitespace\n"
       "  set datafile nocolumnheaders\n"
       "  afsmc_series_of = GPVAL_PWD\n"
       "}\n"
       "set datafile separator whitespace\n"
       "set datafile nocolumnheaders\n";
  return s;
}

std::string limit_value(double limit, bool degrees) {
  return std::isfinite(limit) && limit > 0 ? gp::number(degrees ? rad2deg(limit) : limit)
                                           : std::string("NaN");
}

}  // namespace afsmc::io
