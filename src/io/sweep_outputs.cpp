#include "afsmc_io/sweep_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "afsmc_io/output_folder.hpp"
#include "afsmc_io/text_format.hpp"
#include "gnuplot_script.hpp"

namespace afsmc::io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The grid axes' points (the choice values of the campaign's first grid_axes() keys).
std::vector<const std::vector<double>*> axes(const Campaign& c) {
  std::vector<const std::vector<double>*> a;
  for (std::size_t g = 0; g < c.grid_axes(); ++g)
    a.push_back(&c.vary()[g].distribution.parameters);
  return a;
}

std::size_t metric_index(const Campaign& campaign, const std::string& name) {
  const auto& metrics = campaign.metrics();
  for (std::size_t m = 0; m < metrics.size(); ++m)
    if (name == metrics[m].name) return m;
  throw std::invalid_argument("sweep: no campaign metric " + name);
}

double rate(const SweepCell& c) {
  return c.runs > 0 ? static_cast<double>(c.passed) / static_cast<double>(c.runs) : kNaN;
}

// A cell's pass rate in a table: "—" where no run was flown (an interrupted sweep).
std::string rate_cell(const SweepCell& c) {
  return c.runs > 0 ? fmt::format("{:.0f} %", 100.0 * rate(c)) : std::string("—");
}

// The runs an entry flew.
std::int64_t flown_runs(const SweepEntry& e) {
  std::int64_t n = 0;
  e.results->for_each([&](const RunRecord&) { ++n; });
  return n;
}

// The pass rate a figure draws: NaN where no run was flown (every draw rejected), so that such
// a point shows as "rejected", not as a failure.
double flown_rate(const SweepCell& c) {
  return c.finished + c.diverged > 0 ? rate(c) : kNaN;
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

// The campaign metric of a sweep metric's name.
const CampaignMetric& metric_of(const Campaign& campaign, const std::string& name) {
  return campaign.metrics().at(metric_index(campaign, name));
}

// "depth IAE", "cart IAE", "cart actuator variation".
std::string metric_short(const Campaign& campaign, const std::string& name) {
  for (const MetricWords& w : kMetricWords)
    if (name == w.metric) return w.words;
  const CampaignMetric& m = metric_of(campaign, name);
  const std::string& channel = campaign.channels().at(static_cast<std::size_t>(m.channel)).name;
  return fmt::format("{} {}", channel, m.base == "iae" ? "IAE" : "actuator variation");
}

// "depth IAE ∫|z_d − z| dt [m·s]", "cart IAE ∫|e| dt [m·s]".
std::string metric_words(const Campaign& campaign, const std::string& name) {
  for (const MetricWords& w : kMetricWords)
    if (name == w.metric) return fmt::format("{} {}", w.words, w.formula);
  const CampaignMetric& m = metric_of(campaign, name);
  return fmt::format("{} {} [{}]", metric_short(campaign, name),
                     m.base == "iae" ? "∫|e| dt" : "Σ|Δu|/T", m.unit);
}

// The range that shows every cell of an axis whole: half a step beyond its ends.
std::string axis_range(const std::vector<double>& v) {
  const double half = v.size() > 1
                          ? 0.5 * (v.back() - v.front()) / static_cast<double>(v.size() - 1)
                          : std::max(0.5, 0.1 * std::abs(v.front()));
  return fmt::format("[{}:{}]", gp::number(v.front() - half), gp::number(v.back() + half));
}

// Runs of consecutive indices whose cell passed in every realization, as "[a, b]" of their
// values (a single value alone), joined by ", "; "none".
std::string passing_ranges(const std::vector<double>& values, const std::vector<bool>& pass) {
  std::string out;
  for (std::size_t i = 0; i < values.size();) {
    if (!pass[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < values.size() && pass[j + 1])
      ++j;
    out += (out.empty() ? "" : ", ") +
           (i == j ? md_number(values[i])
                   : fmt::format("[{}, {}]", md_number(values[i]), md_number(values[j])));
    i = j + 1;
  }
  return out.empty() ? "none" : out;
}

// A CSV field: as is, or quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void check(const SweepEntry& e) {
  if (e.campaign == nullptr || e.results == nullptr || e.campaign->grid_axes() == 0)
    throw std::invalid_argument("sweep: an entry without a grid campaign");
}

}  // namespace

std::vector<std::string> sweep_metrics(const Campaign& campaign) {
  std::vector<std::string> names;
  for (const char* base : {"iae", "actuator_variation"})
    for (const CampaignMetric& m : campaign.metrics())
      if (m.base == base && m.channel >= 0) names.push_back(m.name);
  return names;
}

std::vector<SweepCell> sweep_cells(const Campaign& campaign, const CampaignResults& results) {
  const auto a = axes(campaign);
  std::size_t cells = 1;
  for (const auto* values : a)
    cells *= values->size();
  const std::int64_t realizations = campaign.options().realizations;
  const std::vector<std::string> names = sweep_metrics(campaign);
  std::vector<SweepCell> out(cells);
  std::vector<std::vector<std::int64_t>> counts(cells, std::vector<std::int64_t>(names.size()));
  for (std::size_t c = 0; c < cells; ++c) {
    std::size_t rest = c;
    out[c].point.resize(a.size());
    for (std::size_t g = a.size(); g-- > 0;) {
      out[c].point[g] = (*a[g])[rest % a[g]->size()];
      rest /= a[g]->size();
    }
    out[c].means.assign(names.size(), 0.0);
  }
  std::vector<std::size_t> metrics;
  metrics.reserve(names.size());
  for (const std::string& m : names)
    metrics.push_back(metric_index(campaign, m));
  results.for_each([&](const RunRecord& r) {
    SweepCell& cell = out.at(static_cast<std::size_t>(r.index / realizations));
    ++cell.runs;
    cell.passed += r.outcome == RunOutcome::finished && r.acceptance_passed ? 1 : 0;
    cell.finished += r.outcome == RunOutcome::finished ? 1 : 0;
    cell.diverged += r.outcome == RunOutcome::diverged ? 1 : 0;
    cell.bad_input += r.outcome == RunOutcome::bad_input ? 1 : 0;
    if (r.outcome != RunOutcome::finished) return;
    auto& n = counts[static_cast<std::size_t>(r.index / realizations)];
    for (std::size_t k = 0; k < metrics.size(); ++k)
      if (std::isfinite(r.metrics[metrics[k]])) {
        cell.means[k] += r.metrics[metrics[k]];
        ++n[k];
      }
  });
  for (std::size_t c = 0; c < cells; ++c)
    for (std::size_t k = 0; k < metrics.size(); ++k)
      out[c].means[k] =
          counts[c][k] > 0 ? out[c].means[k] / static_cast<double>(counts[c][k]) : kNaN;
  return out;
}

std::string sweep_grid_csv(const std::vector<SweepEntry>& entries) {
  if (entries.empty()) return {};
  check(entries.front());
  std::string out = "controller";
  for (std::size_t g = 0; g < entries.front().campaign->grid_axes(); ++g)
    out += "," + entries.front().campaign->vary()[g].key;
  out += ",runs,passed,pass_rate,finished,diverged,bad_input";
  for (const std::string& m : sweep_metrics(*entries.front().campaign))
    out += ",mean_" + m;
  out += '\n';
  for (const SweepEntry& e : entries) {
    check(e);
    for (const SweepCell& c : sweep_cells(*e.campaign, *e.results)) {
      if (e.interrupted && c.runs == 0) continue;  // not flown
      out += csv_field(e.controller);
      for (const double p : c.point) {
        out += ',';
        append_number(out, p);
      }
      out += fmt::format(",{},{},", c.runs, c.passed);
      append_number(out, rate(c));
      out += fmt::format(",{},{},{}", c.finished, c.diverged, c.bad_input);
      for (const double m : c.means) {
        out += ',';
        append_number(out, m);
      }
      out += '\n';
    }
  }
  return out;
}

std::string sweep_envelope_markdown(const std::string& scenario,
                                    const std::vector<SweepEntry>& entries) {
  if (entries.empty()) return {};
  check(entries.front());
  const Campaign& first = *entries.front().campaign;
  const auto a = axes(first);
  const std::string key1 = first.vary()[0].key;
  std::string md = fmt::format(
      "# afsmc sweep: {}\n\nEvery controller flies the same grid points with the same {} "
      "realization{} per point (the same seeds and current). Pass rate: the fraction of a "
      "point's realizations that finished within the acceptance. Passing envelope: where every "
      "realization passed.\n",
      md_cell(scenario), first.options().realizations,
      first.options().realizations == 1 ? "" : "s");
  std::vector<std::vector<SweepCell>> all;
  std::vector<std::int64_t> flown;
  std::string never, partly;
  for (const SweepEntry& e : entries) {
    check(e);
    all.push_back(sweep_cells(*e.campaign, *e.results));
    flown.push_back(flown_runs(e));
    if (!e.interrupted) continue;
    std::string& list = flown.back() == 0 ? never : partly;
    list += fmt::format("{}{}", list.empty() ? "" : ", ", md_cell(e.controller));
    if (flown.back() > 0) list += fmt::format(" ({} of {} runs)", flown.back(), e.campaign->runs());
  }
  if (!never.empty() || !partly.empty())
    md += fmt::format(
        "\n**Interrupted** (SIGINT or SIGTERM): the counts below cover only the runs that were "
        "flown; a point without a run shows \"—\".{}{}\n",
        partly.empty() ? "" : fmt::format(" Stopped part-way: {}.", partly),
        never.empty() ? "" : fmt::format(" Never flown: {}.", never));
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::vector<SweepCell>& cells = all[k];
    if (entries[k].interrupted && flown[k] == 0) {
      md += fmt::format(
          "\n## {}\n\nNever flown: the sweep was interrupted before this controller's turn.\n",
          md_cell(entries[k].controller));
      continue;
    }
    std::int64_t passing = 0, cells_flown = 0;
    for (const SweepCell& c : cells) {
      passing += c.runs > 0 && c.passed == c.runs ? 1 : 0;
      cells_flown += c.runs > 0 ? 1 : 0;
    }
    md += fmt::format("\n## {}\n\nPassing points: {} of {}{}.\n\n", md_cell(entries[k].controller),
                      passing, cells.size(),
                      entries[k].interrupted ? fmt::format(" ({} flown)", cells_flown) : "");
    if (a.size() == 1) {
      md += fmt::format("| `{}` | pass rate |\n|---|---|\n", md_cell(key1));
      std::vector<bool> pass;
      for (const SweepCell& c : cells) {
        md += fmt::format("| {} | {} |\n", md_number(c.point[0]), rate_cell(c));
        pass.push_back(c.runs > 0 && c.passed == c.runs);
      }
      md += fmt::format("\nPassing envelope: `{}` in {}.\n", md_cell(key1),
                        passing_ranges(*a[0], pass));
      continue;
    }
    // Two (or more: the first two shown, the others at each of their points in turn) axes.
    const std::string key2 = first.vary()[1].key;
    const std::size_t n2 = a[1]->size();
    const std::size_t block = cells.size() / (a[0]->size() * n2);
    md +=
        fmt::format("Pass rate [%], `{}` down, `{}` across:\n\n| |", md_cell(key1), md_cell(key2));
    for (const double v : *a[1])
      md += fmt::format(" {} |", md_number(v));
    md += "\n|---|";
    for (std::size_t j = 0; j < n2; ++j)
      md += "---|";
    md += "\n";
    std::string envelope =
        fmt::format("\n| `{}` | passing `{}` |\n|---|---|\n", md_cell(key1), md_cell(key2));
    for (std::size_t i = 0; i < a[0]->size(); ++i) {
      md += fmt::format("| {} |", md_number((*a[0])[i]));
      std::vector<bool> pass;
      for (std::size_t j = 0; j < n2; ++j) {
        const SweepCell& c = cells[(i * n2 + j) * block];
        md += fmt::format(" {} |", c.runs > 0 ? fmt::format("{:.0f}", 100.0 * rate(c)) : "—");
        pass.push_back(c.runs > 0 && c.passed == c.runs);
      }
      md += "\n";
      envelope += fmt::format("| {} | {} |\n", md_number((*a[0])[i]), passing_ranges(*a[1], pass));
    }
    md += envelope;
  }
  if (entries.size() == 2 && flown[0] > 0 && flown[1] > 0) {
    std::int64_t both = 0, first_only = 0, second_only = 0, neither = 0;
    for (std::size_t c = 0; c < all[0].size(); ++c) {
      if (all[0][c].runs == 0 || all[1][c].runs == 0) continue;  // not flown by both
      const bool p0 = all[0][c].runs > 0 && all[0][c].passed == all[0][c].runs;
      const bool p1 = all[1][c].runs > 0 && all[1][c].passed == all[1][c].runs;
      both += p0 && p1;
      first_only += p0 && !p1;
      second_only += !p0 && p1;
      neither += !p0 && !p1;
    }
    md += fmt::format(
        "\n## Side by side{}\n\n| passing points | count |\n|---|---|\n| both | {} |\n| {} only | "
        "{} "
        "|\n| {} only | {} |\n| neither | {} |\n",
        entries[0].interrupted || entries[1].interrupted ? " (the points both flew)" : "", both,
        md_cell(entries[0].controller), first_only, md_cell(entries[1].controller), second_only,
        neither);
  }
  md +=
      "\nFiles: `grid.csv` (every point of every controller), `figures/`, and per controller "
      "its campaign folder (runs.csv, summary.md, summary.json, envelope.csv).\n";
  return md;
}

std::vector<FigureScript> sweep_figure_scripts(const std::string& scenario,
                                               const std::vector<SweepEntry>& entries,
                                               const std::string& metric) {
  std::vector<FigureScript> scripts;
  if (entries.empty()) return scripts;
  check(entries.front());
  const Campaign& first = *entries.front().campaign;
  const std::vector<std::string> names = sweep_metrics(first);
  const auto it = std::find(names.begin(), names.end(), metric);
  if (it == names.end()) throw std::invalid_argument("sweep: no sweep metric " + metric);
  const auto m = static_cast<std::size_t>(it - names.begin());
  const auto a = axes(first);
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
        gp::quote(key1), rate_plot, gp::quote(metric_label), metric_plot);
    s += gp::multi_output("pass_rate", body, 1000, 800);
    scripts.push_back({"pass_rate", s});
    return scripts;
  }
  const std::string key2 = first.vary()[1].key;
  for (const SweepEntry& e : entries) {
    if (e.interrupted && flown_runs(e) == 0) continue;  // never flown: no map to draw
    const std::vector<SweepCell> cells = sweep_cells(*e.campaign, *e.results);
    const std::size_t n1 = a[0]->size(), n2 = a[1]->size();
    const std::size_t block = cells.size() / (n1 * n2);
    std::string data = "$cells << EOD\n";
    for (std::size_t i = 0; i < n1; ++i) {
      for (std::size_t j = 0; j < n2; ++j) {
        const SweepCell& c = cells[(i * n2 + j) * block];
        const double r = flown_rate(c);
        data += fmt::format("{} {} {} {} {}\n", gp::number(c.point[0]), gp::number(c.point[1]),
                            gp::number(100.0 * r), gp::number(c.means[m]),
                            // A datablock's string field: in double quotes, which gnuplot strips
                            // (it prints single ones).
                            std::isnan(r) ? "\"rejected\"" : fmt::format("\"{:.0f}\"", 100.0 * r));
      }
      data += "\n";
    }
    data += "EOD\n";
    const std::string name = "heatmap_" + safe_folder_name(e.controller, "controller");
    std::string s = fmt::format(
        "# afsmc sweep figure '{}': pass rate and {} of {} over ({}, {}).\nreset\nload "
        "'common.gp'\n{}",
        name, metric, e.controller, key1, key2, data);
    // The pass rate written in each cell while there is room for it.
    const std::string labels =
        n1 <= 12 && n2 <= 12 ? ", $cells using 1:2:5 with labels font ',9' notitle" : "";
    const std::string body = fmt::format(
        "  set multiplot layout 1,2 title {} noenhanced font ',14'\n"
        "  set xlabel {} noenhanced\n  set ylabel {} noenhanced\n  set grid noxtics noytics\n"
        "  set tics out nomirror\n  unset key\n  set xrange {}\n  set yrange {}\n"
        "  set title 'pass rate [%] (blank: {})'\n  set cbrange [0:100]\n"
        "  set palette defined (0 '#d73027', 50 '#fee08b', 100 '#1a9850')\n"
        "  plot $cells using 1:2:3 with image{}\n"
        "  set title {}\n  set cbrange [*:*]\n"
        "  set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
        "  plot $cells using 1:2:4 with image\n  unset multiplot\n",
        gp::quote(fmt::format("{}: {}, {} realization{} per point", scenario, e.controller,
                              e.campaign->options().realizations,
                              e.campaign->options().realizations == 1 ? "" : "s")),
        gp::quote(key1), gp::quote(key2), axis_range(*a[0]), axis_range(*a[1]),
        e.interrupted ? "not flown (interrupted), or every run rejected" : "every run rejected",
        labels,
        gp::quote(metric_label + (e.interrupted
                                      ? ", over the finished runs (blank: none)"
                                      : ", over the finished runs (blank: none finished)")));
    s += gp::multi_output(name, body, 1400, 600);
    scripts.push_back({name, s});
  }
  return scripts;
}

}  // namespace afsmc::io
