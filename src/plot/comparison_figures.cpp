#include "afsmc_io/comparison_figures.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "afsmc_io/metric_fields.hpp"
#include "afsmc_io/run_outputs.hpp"
#include "figure_kit.hpp"
#include "gnuplot_script.hpp"

namespace afsmc::io {

namespace {

//! fin_spectra (actuators that are angles: fins) or actuator_spectra: one panel per channel, each
//! controller's actuator density in it (log–log), from the runs' spectrum.csv; none unless every
//! run has one.
std::optional<FigureScript> spectra_overlay(const std::filesystem::path& figures_dir,
                                            const std::string& scenario,
                                            const std::vector<ComparisonEntry>& entries) {
  std::error_code ec;
  for (const ComparisonEntry& e : entries)
    if (e.channels.size() != entries.front().channels.size() ||
        !std::filesystem::is_regular_file(e.run_dir / "spectrum.csv", ec))
      return std::nullopt;
  const std::vector<sim::ChannelSpec>& channels = entries.front().channels;
  if (channels.empty()) return std::nullopt;
  // Fins (control surfaces: actuators that are angles) or actuators in general.
  const std::string name =
      std::all_of(channels.begin(), channels.end(),
                  [](const sim::ChannelSpec& c) { return c.actuator_unit == "rad"; })
          ? "fin_spectra"
          : "actuator_spectra";
  std::string s = fmt::format(
      "# afsmc comparison overlay '{0}': each controller's actuator power spectral\n"
      "# density (Welch, from its spectrum.csv), one panel per channel. Run from this\n"
      "# directory: gnuplot {0}.gp; gnuplot figures.gp draws all.\n",
      name);
  s += "reset\nload 'common.gp'\n"
       "set datafile separator ','\nset datafile columnheaders\n"
       "set logscale xy\nset format y '10^{%T}'\nset autoscale xfix\n"
       "set grid xtics ytics lc rgb '#dddddd'\n";
  s += fmt::format("set lmargin at screen {}\nset rmargin at screen {}\n", gp::kLeft, gp::kRight);
  const std::size_t n = channels.size();
  const int height = static_cast<int>(std::min<std::size_t>(150 + 260 * n, 2000));
  const double top = 1.0 - 95.0 / height, bottom = 70.0 / height;
  const double step = (top - bottom) / static_cast<double>(n), gap = 40.0 / height;
  std::string body =
      fmt::format("  set multiplot title {} noenhanced\n",
                  gp::quote(fmt::format(
                      "{}: actuator power spectral density, one panel per channel", scenario)));
  for (std::size_t c = 0; c < n; ++c) {
    const double panel_top = top - step * static_cast<double>(c);
    const bool last = c + 1 == n;
    const std::string unit = actuator_unit(channels[c]);
    body +=
        fmt::format("  set tmargin at screen {}\n  set bmargin at screen {}\n  set ylabel {}\n",
                    panel_top, panel_top - step + gap,
                    gp::double_quote(fmt::format(
                        "{{/:Bold {}}} ({}) PSD [{}²/Hz]", gp::enhanced_literal(channels[c].name),
                        gp::enhanced_literal(channels[c].actuator), unit == "deg" ? "°" : unit)));
    body += last ? "  set format x '%g'\n  set xlabel 'frequency f [Hz]'\n"
                 : "  set format x '%g'\n  unset xlabel\n";
    if (c > 0) body += "  unset key\n";
    std::vector<std::string> elements;
    const std::string column = spectrum_column(channels[c]);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const auto data = std::filesystem::relative(entries[i].run_dir / "spectrum.csv", figures_dir);
      elements.push_back(fmt::format(
          R"({0} using 1:(column("{1}") > 0 ? column("{1}") : NaN) with lines lt {2} lw 1.5 title {3})",
          gp::quote(data.string()), column, i + 1, gp::quote(entries[i].controller)));
    }
    body += fmt::format("  plot {}\n", fmt::join(elements, ", "));
  }
  body += "  unset multiplot\n";
  s += gp::multi_output(name, body, gp::kWidth, height);
  return FigureScript{name, std::move(s)};
}

//! The overlays of a plant's channels (a plant without an overlay hook of its own): per
//! channel its output with its reference, and its actuator.
OverlayPlan channel_overlays(const FigureOptions& options) {
  OverlayPlan p;
  p.columns_doc = "1 t [s]";
  p.using_expr = "(column(\"t\"))";
  int k = 1;
  const auto value = [](const std::string& column, bool degrees) {
    return degrees ? fmt::format(":(deg(column(\"{}\")))", column)
                   : fmt::format(":(column(\"{}\"))", column);
  };
  for (const FigureOptions::Channel& c : options.channels) {
    const sim::ColumnInfo y = column_words(options, c.spec.output),
                          u = column_words(options, c.spec.actuator);
    const bool angle = c.spec.angle, fin = c.spec.actuator_unit == "rad";
    const std::string y_unit = angle ? "°" : c.spec.unit, u_unit = fin ? "°" : c.spec.actuator_unit;
    p.using_expr +=
        value(c.spec.output, angle) + value(c.spec.reference, angle) + value(c.spec.actuator, fin);
    p.columns_doc +=
        fmt::format(", {} {} [{}], {} {} [{}], {} {} [{}]", k + 1, c.spec.output, y_unit, k + 2,
                    c.spec.reference, y_unit, k + 3, c.spec.actuator, u_unit);
    const std::string limit = "afsmc_limit_" + c.spec.actuator;
    p.limits += fmt::format("{} = {}  # the {}'s amplitude limit [{}]; NaN: none drawn\n", limit,
                            limit_value(c.spec.actuator_limit, fin), u.words, u_unit);
    p.overlays.push_back({c.spec.name, fmt::format("{} {}", y.words, y.symbol), c.reference,
                          fmt::format("{} [{}]", y.symbol, y_unit), k + 1, k + 2, false, false});
    p.overlays.push_back({c.spec.actuator, u.words, "", fmt::format("{} [{}]", u.symbol, u_unit),
                          k + 3, 0, false, true, limit, u_unit});
    k += 3;
  }
  // Each angle of the state that no channel tracks (a pendulum, a beam, a rotor): what a reader
  // of an under-actuated plant checks first.
  for (const sim::ColumnInfo& col : options.columns) {
    if (col.unit != "rad" ||
        std::any_of(options.channels.begin(), options.channels.end(),
                    [&](const FigureOptions::Channel& c) { return c.spec.output == col.name; }))
      continue;
    p.using_expr += value(col.name, true);
    p.columns_doc += fmt::format(", {} {} [°]", k + 1, col.name);
    p.overlays.push_back({col.name, fmt::format("{} {}", col.words, col.symbol), "",
                          fmt::format("{} [°]", col.symbol), k + 1, 0, false, false});
    k += 1;
  }
  return p;
}

}  // namespace

std::vector<FigureScript> overlay_scripts(const std::filesystem::path& figures_dir,
                                          const std::string& scenario,
                                          const std::vector<ComparisonEntry>& entries,
                                          const FigureOptions& options) {
  if (entries.empty()) return {};
  // common.gp: the look, and per controller one datablock $runN read from its trajectory.csv:
  // what the plant's overlay hook reads when it has one, else per channel its output, reference
  // and actuator.
  const OverlayPlan plan = Plants::visit(static_cast<std::size_t>(options.plant), [&](auto plant) {
    using P = decltype(plant);
    if constexpr (requires { P::overlay_plan(options); })
      return P::overlay_plan(options);
    else
      return channel_overlays(options);
  });
  const std::string& columns_doc = plan.columns_doc;
  const std::string& using_expr = plan.using_expr;
  const std::string& limits = plan.limits;
  const std::vector<OverlayPlan::Overlay>& overlays = plan.overlays;
  std::string common = fmt::format(
      "# afsmc comparison overlays: what every overlay script of this folder loads first: the\n"
      "# look, then each controller's run read once per gnuplot session from its\n"
      "# trajectory.csv into $runN ({}).\n",
      columns_doc);
  common += gp::style();
  common += limits;
  common +=
      "if (!exists(\"afsmc_runs_of\") || afsmc_runs_of ne GPVAL_PWD) {\n"
      "  set datafile separator ','\n  set datafile columnheaders\n"
      "  deg(x) = x*180/pi\n"
      "  ssa(a) = a - 2*pi*ceil((a - pi)/(2*pi))\n"
      "  unwrap(x) = (afsmc_uw_off = afsmc_uw_prev != afsmc_uw_prev ? 0 : x - afsmc_uw_prev > "
      "pi ? afsmc_uw_off - 2*pi : x - afsmc_uw_prev < -pi ? afsmc_uw_off + 2*pi : "
      "afsmc_uw_off, afsmc_uw_prev = x, x + afsmc_uw_off)\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto data = std::filesystem::relative(entries[i].run_dir / "trajectory.csv", figures_dir);
    common += fmt::format(
        "  # {0}\n  afsmc_uw_prev = NaN\n  afsmc_uw_off = 0\n  set table $run{1}\n"
        "  plot {2} using {3} with table\n"
        "  unset table\n",
        entries[i].controller, i + 1, gp::quote(data.string()), using_expr);
  }
  common +=
      "  afsmc_runs_of = GPVAL_PWD\n}\n"
      "set datafile separator whitespace\nset datafile nocolumnheaders\n";
  std::vector<FigureScript> scripts{{"common", common, false}};

  const std::size_t n = entries.size();
  // Panels stacked, one per controller, sharing the time axis and the y range.
  const int height = static_cast<int>(std::min<std::size_t>(150 + 190 * n, 2000));
  const double top = 1.0 - 95.0 / height, bottom = 70.0 / height;
  const double step = (top - bottom) / static_cast<double>(n), gap = 12.0 / height;
  for (const auto& o : overlays) {
    std::string title = fmt::format("{}: {}", scenario, o.what);
    if (!o.reference.empty()) title += fmt::format(", reference {}", o.reference);
    title += n > 1 ? ", one panel per controller" : "";
    std::string s = fmt::format(
        "# afsmc comparison overlay '{0}': {1} of every controller, one panel each (the same\n"
        "# axes). Run from this directory: gnuplot {0}.gp; gnuplot figures.gp draws all.\n"
        "reset\nload 'common.gp'\n",
        o.name, o.what);
    // One time axis for every panel: from the earliest to the latest sample of any run (a run
    // that diverged early is drawn on the same axis as the others, not stretched).
    s += "afsmc_t0 = NaN\nafsmc_t1 = NaN\n";
    for (std::size_t i = 0; i < n; ++i)
      s += fmt::format(
          "stats $run{} using 1 nooutput\n"
          "afsmc_t0 = afsmc_t0 == afsmc_t0 && afsmc_t0 < STATS_min ? afsmc_t0 : STATS_min\n"
          "afsmc_t1 = afsmc_t1 == afsmc_t1 && afsmc_t1 > STATS_max ? afsmc_t1 : STATS_max\n",
          i + 1);
    // (before any range is set: stats filters its column by the ranges in force)
    // The y range every panel shares.
    if (o.fin) {
      s += fmt::format("if ({0} == {0}) {{ afsmc_lo = -1.18*{0}; afsmc_hi = 1.18*{0} }} else {{\n",
                       o.limit);
    } else {
      s += "if (1) {\n";
    }
    s += "  afsmc_lo = NaN\n  afsmc_hi = NaN\n";
    for (std::size_t i = 0; i < n; ++i)
      for (const int c : {o.column, o.reference_column}) {
        if (c == 0) continue;
        s += fmt::format(
            "  stats $run{0} using {1} nooutput\n"
            "  afsmc_lo = afsmc_lo == afsmc_lo && afsmc_lo < STATS_min ? afsmc_lo : STATS_min\n"
            "  afsmc_hi = afsmc_hi == afsmc_hi && afsmc_hi > STATS_max ? afsmc_hi : STATS_max\n",
            i + 1, c);
      }
    s += "  afsmc_pad = afsmc_hi > afsmc_lo ? 0.06*(afsmc_hi - afsmc_lo) : 0.5\n"
         "  afsmc_lo = afsmc_lo - afsmc_pad\n  afsmc_hi = afsmc_hi + afsmc_pad\n}\n";
    s += o.reversed ? "set yrange [afsmc_hi:afsmc_lo]\n" : "set yrange [afsmc_lo:afsmc_hi]\n";
    s += fmt::format(
        "if (afsmc_t1 > afsmc_t0) {{ set xrange [afsmc_t0:afsmc_t1] }} else {{ set autoscale xfix "
        "}}\nset xzeroaxis lt -1 lw 0.5\n"
        "set lmargin at screen {}\nset rmargin at screen {}\n",
        gp::kLeft, gp::kRight);
    std::string body = fmt::format("  set multiplot title {} noenhanced\n", gp::quote(title));
    for (std::size_t i = 0; i < n; ++i) {
      const double panel_top = top - step * static_cast<double>(i);
      const double panel_bottom = panel_top - step + gap;
      const bool last = i + 1 == n;
      body += fmt::format(
          "  set tmargin at screen {}\n  set bmargin at screen {}\n"
          "  # The controller names its panel in the y label, beside no data.\n"
          "  set ylabel {}\n",
          panel_top, panel_bottom,
          gp::double_quote(fmt::format("{{/:Bold {}}}\n{}",
                                       gp::enhanced_literal(entries[i].controller), o.ylabel)));
      body += last ? "  set format x '%g'\n  set xlabel 'time t [s]'\n"
                   : "  set format x ''\n  unset xlabel\n";
      if (i > 0) body += "  unset key\n";
      std::vector<std::string> elements{
          fmt::format("$run{} using 1:{} with lines ls 1 lw {} title {}", i + 1, o.column,
                      o.fin ? "1" : "2", gp::quote(o.fin ? std::string("actual") : plan.measured))};
      if (o.reference_column != 0)
        elements.push_back(fmt::format("$run{} using 1:{} with lines ls 2 title 'reference'", i + 1,
                                       o.reference_column));
      const std::string plot = fmt::format("plot {}", fmt::join(elements, ", "));
      if (o.fin)
        body += fmt::format(
            "  if ({2} == {2}) {{\n    {0}, {2} with lines ls 4 title sprintf('limit ±%.4g{3}', "
            "{2}), -{2} with lines ls 4 notitle\n  }} else {{\n    {1}\n  }}\n",
            plot, plot, o.limit, o.unit == "°" ? std::string("°") : " " + o.unit);
      else
        body += "  " + plot + "\n";
    }
    body += "  unset multiplot\n";
    s += gp::multi_output(o.name, body, gp::kWidth, height);
    scripts.push_back({o.name, s});
  }
  if (auto spectra = spectra_overlay(figures_dir, scenario, entries))
    scripts.push_back(std::move(*spectra));
  return scripts;
}

}  // namespace afsmc::io
