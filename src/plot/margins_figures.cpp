#include "afsmc_io/margins_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

#include "afsmc_io/text_format.hpp"
#include "gnuplot_script.hpp"

namespace afsmc::io {

namespace {

std::string margin_words(const sim::StabilityMargins& m) {
  const auto part = [](double v, double at, const char* what, const char* unit) {
    return std::isfinite(v)
               ? fmt::format("{} {}{} at {} rad/s", what, md_number(v), unit, md_number(at))
               : fmt::format("{}: none", what);
  };
  return fmt::format("{}; {}; delay margin {}",
                     part(m.phase_margin_deg, m.crossover, "phase margin", "°"),
                     part(m.gain_margin_db, m.gain_margin_at, "gain margin", " dB"),
                     std::isfinite(m.delay_margin_s) ? md_number(m.delay_margin_s) + " s" : "none");
}

// A vertical line at ω = at (gnuplot arrow and label `id`) with `label` at graph height y; none
// where the margin has no frequency.
std::string marker(int id, double at, std::string_view line, std::string_view colour,
                   std::string_view label, double y) {
  if (!std::isfinite(at)) return {};
  return fmt::format(
      "  set arrow {0} from {1}, graph 0 to {1}, graph 1 nohead {2}\n"
      "  set label {0} ' {3}' at {1}, graph {4} left font ',10' tc rgb '{5}'\n",
      id, gp::number(at), line, label, gp::number(y), colour);
}

std::string figure(const MarginsResult& r, const ChannelLoop& c) {
  const std::string name = "loop_" + c.channel;
  // loop_response.csv: channel, omega_rad_s, loop_magnitude, loop_phase_deg, sensitivity.
  const std::string mine = fmt::format("(strcol(1) eq {} ? {{}} : NaN)", gp::quote(c.channel));
  const auto col = [&](const char* expr) { return fmt::format(fmt::runtime(mine), expr); };
  const sim::StabilityMargins& m = c.margins;
  const std::vector<double> phase = loop_phase_deg(c);
  const double lo = *std::min_element(phase.begin(), phase.end()),
               hi = *std::max_element(phase.begin(), phase.end());
  std::string s = gp::style(false);
  s += "set datafile separator ','\nset logscale x\nset format x '10^{%T}'\n";
  s += fmt::format("set xrange [{}:{}]\n", gp::number(c.omega.front()), gp::number(c.omega.back()));
  s += "set key top right horizontal maxrows 1 samplen 3 noopaque nobox\n";
  std::string body = fmt::format(
      "  set multiplot title {} noenhanced font ',13'\n",
      gp::double_quote(fmt::format("{}: the {} loop broken at its command ({} RMS injected)\n{}",
                                   r.scenario, c.channel, injection_words(c), margin_words(m))));
  // The gain panel.
  body += "  set lmargin at screen 0.09\n  set rmargin at screen 0.97\n";
  body += "  set tmargin at screen 0.86\n  set bmargin at screen 0.52\n";
  body += "  set format x ''\n  unset xlabel\n  set ylabel 'loop gain |L(jω)| [dB]'\n";
  body += "  unset arrow\n  unset label\n";
  body += marker(1, m.crossover, "ls 4", "#555555", "gain crossover", 0.08);
  body += fmt::format(
      "  plot '../loop_response.csv' every ::1 using 2:{} with linespoints ls 1 pt 7 ps 0.5 "
      "title 'measured', \\\n       0 with lines ls 4 title '0 dB'\n",
      col("(20*log10($3))"));
  // The phase panel, with the −180° lines in its range.
  body += "  set tmargin at screen 0.48\n  set bmargin at screen 0.1\n";
  body += "  set format x '10^{%T}'\n  set xlabel 'frequency ω [rad/s] (log scale)'\n";
  body += "  set ylabel 'loop phase ∠L(jω) [°]'\n  unset arrow\n  unset label\n";
  std::string lines;
  int n = 0;
  const auto first = static_cast<long>(std::floor((lo + 180.0) / 360.0)) - 1,
             last = static_cast<long>(std::ceil((hi + 180.0) / 360.0)) + 1;
  for (long k = first; k <= last; ++k) {
    const double v = -180.0 + 360.0 * static_cast<double>(k);
    if (v < lo - 90.0 || v > hi + 90.0) continue;
    lines += fmt::format(", \\\n       {} with lines ls 4 notitle", gp::number(v));
    body += fmt::format(
        "  set label {} '{}°' at graph 0.005, first {} left offset 0, 0.6 font ',10' tc rgb "
        "'#555555'\n",
        10 + n++, gp::number(v), gp::number(v));
  }
  body += fmt::format("  set yrange [{}:{}]\n", gp::number(30.0 * std::floor((lo - 30.0) / 30.0)),
                      gp::number(30.0 * std::ceil((hi + 30.0) / 30.0)));
  body += marker(1, m.crossover, "ls 4", "#555555", "", 0.08);
  body += marker(2, m.gain_margin_at, "lc rgb '#d62728' dt 3", "#d62728", "gain margin", 0.92);
  body += marker(3, m.gain_reduction_at, "lc rgb '#9467bd' dt 3", "#9467bd",
                 "gain reduction margin", 0.1);
  body += fmt::format(
      "  plot '../loop_response.csv' every ::1 using 2:{} with linespoints ls 1 pt 7 ps 0.5 "
      "notitle{}\n",
      col("$4"), lines);
  body += "  unset yrange\n";
  body += "  unset multiplot\n";
  s += gp::multi_output(name, body, 1000, 750);
  return s;
}

}  // namespace

std::vector<FigureScript> margins_figure_scripts(const MarginsResult& result) {
  std::vector<FigureScript> scripts;
  for (const ChannelLoop& c : result.channels)
    scripts.push_back({"loop_" + c.channel, figure(result, c), true});
  return scripts;
}

}  // namespace afsmc::io
