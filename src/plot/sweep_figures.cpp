#include "afsmc_io/sweep_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "afsmc_io/output_folder.hpp"
#include "figure_kit.hpp"
#include "gnuplot_script.hpp"

namespace afsmc::io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The pass rate a figure draws: NaN where no run was flown (every draw rejected), so that such
// a point shows as "rejected", not as a failure.
double flown_rate(const SweepCell& c) {
  return c.finished + c.diverged > 0 ? pass_rate(c) : kNaN;
}

// A sweep metric in words: its name (for a plain-text title) and its formula with the unit as
// printed (for an enhanced-text label).
struct MetricWords {
  const char* metric;
  const char* words;
  const char* formula;
};
constexpr MetricWords kMetricWords[] = {
    {"depth_iae_m_s", "depth IAE", "∫|z_d − z| dt [m·s]"},
    {"heading_iae_deg_s", "heading IAE", "∫|ψ_d − ψ| dt [°·s]"},
    {"depth_actuator_variation_deg_per_s", "stern-plane variation", "Σ|Δδ_s|/T [°/s]"},
    {"heading_actuator_variation_deg_per_s", "rudder variation", "Σ|Δδ_r|/T [°/s]"},
};

// "depth IAE", "cart IAE", "cart actuator variation".
std::string metric_short(const Campaign& campaign, const std::string& name) {
  for (const MetricWords& w : kMetricWords)
    if (name == w.metric) return w.words;
  const CampaignMetric& m = sweep_metric(campaign, name);
  const std::string& channel = campaign.channels().at(static_cast<std::size_t>(m.channel)).name;
  return fmt::format("{} {}", channel, m.base == "iae" ? "IAE" : "actuator variation");
}

// "depth IAE ∫|z_d − z| dt [m·s]", "cart IAE ∫|e| dt [m·s]".
std::string metric_words(const Campaign& campaign, const std::string& name) {
  for (const MetricWords& w : kMetricWords)
    if (name == w.metric) return fmt::format("{} {}", w.words, w.formula);
  const CampaignMetric& m = sweep_metric(campaign, name);
  return fmt::format("{} {} [{}]", metric_short(campaign, name),
                     m.base == "iae" ? "∫|e| dt" : "Σ|Δu|/T", m.unit);
}

// The range that shows every cell of an axis whole: half a step beyond its ends.
// Half a grid step of an axis (a cell's half width); for one value a width that shows it.
double half_step(const std::vector<double>& v) {
  return v.size() > 1 ? 0.5 * (v.back() - v.front()) / static_cast<double>(v.size() - 1)
                      : std::max(0.5, 0.1 * std::abs(v.front()));
}

std::string axis_range(const std::vector<double>& v) {
  const double half = half_step(v);
  return fmt::format("[{}:{}]", gp::number(v.front() - half), gp::number(v.back() + half));
}

}  // namespace

std::vector<FigureScript> sweep_figure_scripts(const std::string& scenario,
                                               const std::vector<SweepEntry>& entries,
                                               const std::string& metric) {
  std::vector<FigureScript> scripts;
  if (entries.empty()) return scripts;
  check_sweep_entry(entries.front());
  const Campaign& first = *entries.front().campaign;
  if (first.grid_axes() == 0) return scripts;  // one point: nothing to map
  const std::vector<std::string> names = sweep_metrics(first);
  const auto it = std::find(names.begin(), names.end(), metric);
  if (it == names.end()) throw std::invalid_argument("sweep: no sweep metric " + metric);
  const auto m = static_cast<std::size_t>(it - names.begin());
  const auto a = sweep_axes(first);
  scripts.push_back(
      {"common", "# afsmc sweep figures: the shared look.\n" + gp::style(false), false});
  const std::string key1 = first.vary()[0].key;
  const std::string metric_label = "mean " + metric_words(first, metric);
  if (a.size() == 1) {
    std::string data, rate_plot, metric_plot;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      data += fmt::format("$c{} << EOD\n", k);
      for (const SweepCell& c : sweep_cells(*entries[k].campaign, *entries[k].results))
        data += fmt::format("{} {} {}\n", gp::number(c.point[0]), gp::number(100.0 * flown_rate(c)),
                            gp::number(c.means[m]));
      data += "EOD\n";
      const std::string title = gp::quote(entries[k].controller);
      // Wider lines and larger points first, so that equal curves (every controller passing
      // everywhere) stay visible one over the other.
      const std::string style = fmt::format(
          "lt {} lw {} pt {} ps {}", k + 1,
          gp::number(std::max(1.0, 3.5 - 1.25 * static_cast<double>(k))), k % 2 == 0 ? 7 : 6,
          gp::number(std::max(0.6, 1.4 - 0.4 * static_cast<double>(k))));
      rate_plot += fmt::format("{}$c{} using 1:2 with linespoints {} title {} noenhanced",
                               k ? ", " : "", k, style, title);
      metric_plot += fmt::format("{}$c{} using 1:3 with linespoints {} title {} noenhanced",
                                 k ? ", " : "", k, style, title);
    }
    std::string s = fmt::format(
        "# afsmc sweep figure 'pass_rate': pass rate and {} against {}.\nreset\nload "
        "'common.gp'\n{}",
        metric, key1, data);
    const std::string body = fmt::format(
        "  set multiplot layout 2,1 title {} noenhanced font ',14'\n"
        "  # one key, above the upper panel, outside the data of both (same colours below)\n"
        "  set key outside top right horizontal noopaque nobox\n  set xlabel {} noenhanced\n"
        "  set ylabel 'pass rate [%]'\n  set yrange [-5:105]\n  plot {}\n"
        "  unset key\n"
        "  set ylabel {}\n  set yrange [*:*]\n  plot {}\n  unset multiplot\n",
        gp::quote(fmt::format("{}: pass rate and {} over the sweep ({} realization{} per point)",
                              scenario, metric_short(first, metric), first.options().realizations,
                              first.options().realizations == 1 ? "" : "s")),
        gp::quote(axis_label(first.base().plant, key1)), rate_plot, gp::quote(metric_label),
        metric_plot);
    s += gp::multi_output("pass_rate", body, 1000, 800);
    scripts.push_back({"pass_rate", s});
    return scripts;
  }
  const std::string key2 = first.vary()[1].key;
  const PlantId plant = first.base().plant;
  const std::size_t n1 = a[0]->size(), n2 = a[1]->size();
  // The axes: the keys in words, a tic at every grid value while they fit.
  const auto tics = [](const char* axis, const std::vector<double>& v) {
    if (v.size() > 16) return std::string();
    std::string t = fmt::format("  set {}tics (", axis);
    for (std::size_t i = 0; i < v.size(); ++i)
      t += (i ? ", " : "") + gp::number(v[i]);
    return t + ")\n";
  };
  const std::string axes = fmt::format(
      "  set xlabel {} noenhanced\n  set ylabel {} noenhanced\n  set grid noxtics noytics\n"
      "  set tics out nomirror\n  unset key\n  set xrange {}\n  set yrange {}\n{}{}",
      gp::quote(axis_label(plant, key1)), gp::quote(axis_label(plant, key2)), axis_range(*a[0]),
      axis_range(*a[1]), tics("x", *a[0]), tics("y", *a[1]));
  // Grey boxes under the cells a map leaves out (column 6 of $cells is 0 there).
  const std::string grey = fmt::format(
      "$cells using ($6 == 0 ? $1 : NaN):2:({}):({}) with boxxyerror fs solid 1.0 noborder "
      "fc rgb '#bdbdbd', ",
      gp::number(half_step(*a[0])), gp::number(half_step(*a[1])));
  const bool room = n1 <= 12 && n2 <= 12;  // values written in the cells while there is room
  // Colour-blind-safe maps: yellow–green–blue for the pass rate, viridis for the metric, blue–
  // white–red for a difference.
  constexpr const char* kRatePalette = "(0 '#ffffd9', 50 '#7fcdbb', 100 '#1d91c0')";
  constexpr const char* kMetricPalette =
      "(0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')";
  constexpr const char* kDifferencePalette = "(-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')";
  // The cells of entry e: x, y, pass rate [%], the metric where every run passed (else NaN),
  // the rate's label, whether every run passed, the metric's label.
  const auto cells_of = [&](const SweepEntry& e, const std::vector<double>* values) {
    const std::vector<SweepCell> cells = sweep_cells(*e.campaign, *e.results);
    const std::size_t block = cells.size() / (n1 * n2);
    std::string data = "$cells << EOD\n";
    double lo = kNaN, hi = kNaN;
    for (std::size_t i = 0; i < n1; ++i) {
      for (std::size_t j = 0; j < n2; ++j) {
        const std::size_t at = (i * n2 + j) * block;
        const SweepCell& c = cells[at];
        const double r = flown_rate(c);
        const double v = values != nullptr ? (*values)[i * n2 + j] : (r == 1.0 ? c.means[m] : kNaN);
        const bool shown = std::isfinite(v);
        if (shown)
          lo = std::isnan(lo) ? v : std::min(lo, v), hi = std::isnan(hi) ? v : std::max(hi, v);
        // A datablock's string field: in double quotes, which gnuplot strips (it prints single
        // ones).
        data += fmt::format("{} {} {} {} {} {} \"{}\"\n", gp::number(c.point[0]),
                            gp::number(c.point[1]), gp::number(100.0 * r), gp::number(v),
                            std::isnan(r) ? "\"rejected\"" : fmt::format("\"{:.0f}\"", 100.0 * r),
                            shown ? 1 : 0, shown ? fmt::format("{:.3g}", v) : std::string());
      }
      data += "\n";
    }
    return std::tuple{data + "EOD\n", lo, hi};
  };
  const auto realizations = [](const SweepEntry& e) {
    return fmt::format("{} realization{} per point", e.campaign->options().realizations,
                       e.campaign->options().realizations == 1 ? "" : "s");
  };
  const std::string value_labels = room ? ", $cells using 1:2:7 with labels font ',9'" : "";
  for (const SweepEntry& e : entries) {
    if (e.interrupted && flown_runs(e) == 0) continue;  // never flown: no map to draw
    const auto [data, lo, hi] = cells_of(e, nullptr);
    const std::string name = "heatmap_" + safe_folder_name(e.controller, "controller");
    std::string s = fmt::format(
        "# afsmc sweep figure '{}': pass rate and {} of {} over ({}, {}).\nreset\nload "
        "'common.gp'\n{}",
        name, metric, e.controller, key1, key2, data);
    const std::string body = fmt::format(
        "  set multiplot layout 1,2 title {} noenhanced font ',14'\n{}"
        "  set title 'pass rate [%] (blank: {})'\n  set cbrange [0:100]\n"
        "  set palette defined {}\n"
        "  plot $cells using 1:2:3 with image{}\n"
        "  set title {}\n  {}\n  set palette defined {}\n"
        "  plot {}$cells using 1:2:4 with image{}\n  unset multiplot\n",
        gp::quote(fmt::format("{}: {}, {}", scenario, e.controller, realizations(e))), axes,
        e.interrupted ? "not flown (interrupted), or every run rejected" : "every run rejected",
        kRatePalette, room ? ", $cells using 1:2:5 with labels font ',9'" : "",
        gp::quote(metric_label + ", where every run passed (grey: not every run passed)"),
        std::isfinite(lo) && hi > lo
            ? fmt::format("set cbrange [{}:{}]", gp::number(lo), gp::number(hi))
            : std::string("set cbrange [*:*]"),
        kMetricPalette, grey, value_labels);
    s += gp::multi_output(name, body, 1400, 600);
    scripts.push_back({name, s});
  }
  // Every controller after the first against it (the baseline), where both passed every run.
  if (entries.size() < 2 || (entries.front().interrupted && flown_runs(entries.front()) == 0))
    return scripts;
  const SweepEntry& base = entries.front();
  const std::vector<SweepCell> base_cells = sweep_cells(*base.campaign, *base.results);
  const std::size_t base_block = base_cells.size() / (n1 * n2);
  for (std::size_t k = 1; k < entries.size(); ++k) {
    const SweepEntry& e = entries[k];
    if (e.interrupted && flown_runs(e) == 0) continue;
    const std::vector<SweepCell> cells = sweep_cells(*e.campaign, *e.results);
    const std::size_t block = cells.size() / (n1 * n2);
    std::vector<double> difference(n1 * n2, kNaN);
    for (std::size_t i = 0; i < n1 * n2; ++i) {
      const SweepCell& c = cells[i * block];
      const SweepCell& b0 = base_cells[i * base_block];
      if (flown_rate(c) == 1.0 && flown_rate(b0) == 1.0) difference[i] = c.means[m] - b0.means[m];
    }
    const auto [data, lo, hi] = cells_of(e, &difference);
    const double span = std::max(std::abs(lo), std::abs(hi));
    const std::string name =
        fmt::format("difference_{}_vs_{}", safe_folder_name(e.controller, "controller"),
                    safe_folder_name(base.controller, "controller"));
    std::string s = fmt::format(
        "# afsmc sweep figure '{}': {} of {} minus {}'s over ({}, {}), where both passed every "
        "run.\nreset\nload 'common.gp'\n{}",
        name, metric, e.controller, base.controller, key1, key2, data);
    const std::string body = fmt::format(
        "  set title {} noenhanced font ',13'\n{}  set key noautotitle\n"
        "  set cblabel {}\n  set cbrange [{}:{}]\n  set palette defined {}\n"
        "  plot {}$cells using 1:2:4 with image{}\n",
        gp::quote(fmt::format("{}: {} − {}, mean {}, {}; grey: not both passed every run", scenario,
                              e.controller, base.controller, metric_short(first, metric),
                              realizations(e))),
        axes,
        gp::quote(fmt::format("{} − {}: {} (blue: {} lower)", e.controller, base.controller,
                              metric_words(first, metric), e.controller)),
        gp::number(std::isfinite(span) && span > 0 ? -span : -1.0),
        gp::number(std::isfinite(span) && span > 0 ? span : 1.0), kDifferencePalette, grey,
        value_labels);
    s += gp::multi_output(name, body, 1000, 650);
    scripts.push_back({name, s});
  }
  return scripts;
}

}  // namespace afsmc::io
