#include "afsmc_io/sweep_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "afsmc_io/output_folder.hpp"
#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t metric_index(const Campaign& campaign, const std::string& name) {
  const auto& metrics = campaign.metrics();
  for (std::size_t m = 0; m < metrics.size(); ++m)
    if (name == metrics[m].name) return m;
  throw std::invalid_argument("sweep: no campaign metric " + name);
}

// A cell's pass rate in a table: "—" where no run was flown (an interrupted sweep).
std::string rate_cell(const SweepCell& c) {
  return c.runs > 0 ? fmt::format("{:.0f} %", 100.0 * pass_rate(c)) : std::string("—");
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

}  // namespace

std::vector<const std::vector<double>*> sweep_axes(const Campaign& c) {
  std::vector<const std::vector<double>*> a;
  for (std::size_t g = 0; g < c.grid_axes(); ++g)
    a.push_back(&c.vary()[g].distribution.parameters);
  return a;
}

double pass_rate(const SweepCell& c) {
  return c.runs > 0 ? static_cast<double>(c.passed) / static_cast<double>(c.runs) : kNaN;
}

std::int64_t flown_runs(const SweepEntry& e) {
  std::int64_t n = 0;
  e.results->for_each([&](const RunRecord&) { ++n; });
  return n;
}

void check_sweep_entry(const SweepEntry& e) {
  if (e.campaign == nullptr || e.results == nullptr)
    throw std::invalid_argument("sweep: an entry without its campaign");
}

const CampaignMetric& sweep_metric(const Campaign& campaign, const std::string& name) {
  return campaign.metrics().at(metric_index(campaign, name));
}

std::vector<std::string> sweep_metrics(const Campaign& campaign) {
  std::vector<std::string> names;
  for (const char* base : {"iae", "actuator_variation"})
    for (const CampaignMetric& m : campaign.metrics())
      if (m.base == base && m.channel >= 0) names.push_back(m.name);
  return names;
}

std::vector<SweepCell> sweep_cells(const Campaign& campaign, const CampaignResults& results) {
  const auto a = sweep_axes(campaign);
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
  check_sweep_entry(entries.front());
  std::string out = "controller";
  for (std::size_t g = 0; g < entries.front().campaign->grid_axes(); ++g)
    out += "," + entries.front().campaign->vary()[g].key;
  out += ",runs,passed,pass_rate,finished,diverged,bad_input";
  for (const std::string& m : sweep_metrics(*entries.front().campaign))
    out += ",mean_" + m;
  out += '\n';
  for (const SweepEntry& e : entries) {
    check_sweep_entry(e);
    for (const SweepCell& c : sweep_cells(*e.campaign, *e.results)) {
      if (e.interrupted && c.runs == 0) continue;  // not flown
      out += csv_field(e.controller);
      for (const double p : c.point) {
        out += ',';
        append_number(out, p);
      }
      out += fmt::format(",{},{},", c.runs, c.passed);
      append_number(out, pass_rate(c));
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

namespace {

// Runs [begin, end) of a controller: metric m of each finished run (NaN otherwise), and how many
// of those passed their acceptance.
std::vector<double> metric_values(const SweepEntry& e, std::size_t m, std::int64_t begin,
                                  std::int64_t end) {
  std::vector<double> v;
  for (std::int64_t i = begin; i < end; ++i) {
    const bool in = e.results->range().contains(i) && e.results->outcome(i) == RunOutcome::finished;
    v.push_back(in ? e.results->at(i).metrics[m] : std::numeric_limits<double>::quiet_NaN());
  }
  return v;
}

std::int64_t passed_where(const SweepEntry& e, const SweepEntry& other, std::int64_t begin,
                          std::int64_t end) {
  std::int64_t n = 0;
  for (std::int64_t i = begin; i < end; ++i) {
    if (!e.results->range().contains(i) || !other.results->range().contains(i)) continue;
    if (e.results->outcome(i) != RunOutcome::finished ||
        other.results->outcome(i) != RunOutcome::finished)
      continue;
    if (e.results->at(i).acceptance_passed) ++n;
  }
  return n;
}

struct PairedRow {
  std::string controller, baseline, metric;
  std::vector<double> point;  // empty: pooled
  std::int64_t passed = 0, baseline_passed = 0;
  PairedSummary summary;
};

std::vector<PairedRow> paired_rows(const std::vector<SweepEntry>& entries, bool per_point) {
  std::vector<PairedRow> rows;
  if (entries.size() < 2) return rows;
  const SweepEntry& base = entries.front();
  check_sweep_entry(base);
  const Campaign& c = *base.campaign;
  const std::int64_t r = c.options().realizations;
  const std::int64_t cells = c.runs() / r;
  for (std::size_t k = 1; k < entries.size(); ++k) {
    const SweepEntry& e = entries[k];
    check_sweep_entry(e);
    const auto add = [&](std::int64_t begin, std::int64_t end, const std::vector<double>& point) {
      for (const std::string& name : sweep_metrics(c)) {
        const std::size_t m = metric_index(c, name);
        PairedRow row{
            e.controller,
            base.controller,
            name,
            point,
            passed_where(e, base, begin, end),
            passed_where(base, e, begin, end),
            paired_summary(metric_values(e, m, begin, end), metric_values(base, m, begin, end))};
        rows.push_back(std::move(row));
      }
    };
    add(0, c.runs(), {});
    if (!per_point || c.grid_axes() == 0) continue;
    const std::vector<SweepCell> cell = sweep_cells(c, *base.results);
    for (std::int64_t j = 0; j < cells && j < static_cast<std::int64_t>(cell.size()); ++j)
      add(j * r, (j + 1) * r, cell[static_cast<std::size_t>(j)].point);
  }
  return rows;
}

// "12.3 [11.9, 12.8]"
std::string with_interval(const SampleSummary& s) {
  return fmt::format("{} [{}, {}]", md_number(s.mean), md_number(s.ci95_lo), md_number(s.ci95_hi));
}

}  // namespace

std::string sweep_paired_csv(const std::vector<SweepEntry>& entries) {
  const std::vector<PairedRow> rows = paired_rows(entries, true);
  if (rows.empty()) return {};
  const Campaign& c = *entries.front().campaign;
  std::string out = "scope,controller,baseline";
  for (std::size_t g = 0; g < c.grid_axes(); ++g)
    out += "," + c.vary()[g].key;
  out +=
      ",metric,pairs,passed,baseline_passed,mean,mean_ci95_lo,mean_ci95_hi,baseline_mean,"
      "baseline_ci95_lo,baseline_ci95_hi,difference,difference_ci95_lo,difference_ci95_hi,"
      "wilcoxon_p\n";
  for (const PairedRow& row : rows) {
    out += fmt::format("{},{},{}", row.point.empty() ? "pooled" : "point",
                       csv_field(row.controller), csv_field(row.baseline));
    for (std::size_t g = 0; g < c.grid_axes(); ++g) {
      out += ',';
      if (!row.point.empty()) append_number(out, row.point[g]);
    }
    const PairedSummary& p = row.summary;
    out += fmt::format(",{},{},{},{}", row.metric, p.pairs, row.passed, row.baseline_passed);
    for (const double v :
         {p.a.mean, p.a.ci95_lo, p.a.ci95_hi, p.b.mean, p.b.ci95_lo, p.b.ci95_hi, p.difference.mean,
          p.difference.ci95_lo, p.difference.ci95_hi, p.wilcoxon_p}) {
      out += ',';
      append_number(out, v);
    }
    out += '\n';
  }
  return out;
}

std::string sweep_paired_markdown(const std::string& scenario,
                                  const std::vector<SweepEntry>& entries) {
  const std::vector<PairedRow> rows = paired_rows(entries, false);
  if (rows.empty()) return {};
  const bool grid = entries.front().campaign->grid_axes() > 0;
  std::string md = fmt::format(
      "# afsmc sweep: {}, paired\n\nEach controller against `{}` on the same realizations (the "
      "same seeds, current and drawn values){}: per metric the means over the pairs of runs both "
      "finished with their 95 % intervals (Student's t), the mean difference (controller − "
      "baseline) with its interval, and the two-sided p of Wilcoxon's signed-rank test of the "
      "differences.{}\n",
      md_cell(scenario), md_cell(entries.front().controller), grid ? ", pooled over the grid" : "",
      grid ? " Per grid point: paired.csv." : "");
  std::string current;
  for (const PairedRow& row : rows) {
    if (row.controller != current) {
      current = row.controller;
      md += fmt::format(
          "\n## {} against {} ({} pairs; within the acceptance: {} and {})\n\n| metric | {} | {} | "
          "difference | Wilcoxon p |\n|---|---|---|---|---|\n",
          md_cell(row.controller), md_cell(row.baseline), row.summary.pairs, row.passed,
          row.baseline_passed, md_cell(row.controller), md_cell(row.baseline));
    }
    md += fmt::format("| {} | {} | {} | {} | {} |\n", row.metric, with_interval(row.summary.a),
                      with_interval(row.summary.b), with_interval(row.summary.difference),
                      md_number(row.summary.wilcoxon_p));
  }
  return md;
}

std::string sweep_envelope_markdown(const std::string& scenario,
                                    const std::vector<SweepEntry>& entries) {
  if (entries.empty()) return {};
  check_sweep_entry(entries.front());
  const Campaign& first = *entries.front().campaign;
  const auto a = sweep_axes(first);
  const std::string key1 = a.empty() ? std::string() : first.vary()[0].key;
  const std::int64_t r = first.options().realizations;
  std::string md =
      a.empty()
          ? fmt::format(
                "# afsmc sweep: {}\n\nEvery controller flies the scenario as written on the same "
                "{} realization{} (the same seeds and current).\n",
                md_cell(scenario), r, r == 1 ? "" : "s")
          : fmt::format(
                "# afsmc sweep: {}\n\nEvery controller flies the same grid points with the same "
                "{} realization{} per point (the same seeds and current). Pass rate: the fraction "
                "of a point's realizations that finished within the acceptance. Passing envelope: "
                "where every realization passed.\n",
                md_cell(scenario), r, r == 1 ? "" : "s");
  std::vector<std::vector<SweepCell>> all;
  std::vector<std::int64_t> flown;
  std::string never, partly;
  for (const SweepEntry& e : entries) {
    check_sweep_entry(e);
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
    if (a.empty()) {  // no grid: one point, the scenario as written
      const SweepCell& c = cells.front();
      md += fmt::format(
          "\n## {}\n\nWithin the acceptance: {} of {} realizations ({} finished, {} diverged, {} "
          "bad input).\n",
          md_cell(entries[k].controller), c.passed, c.runs, c.finished, c.diverged, c.bad_input);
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
        md += fmt::format(" {} |", c.runs > 0 ? fmt::format("{:.0f}", 100.0 * pass_rate(c)) : "—");
        pass.push_back(c.runs > 0 && c.passed == c.runs);
      }
      md += "\n";
      envelope += fmt::format("| {} | {} |\n", md_number((*a[0])[i]), passing_ranges(*a[1], pass));
    }
    md += envelope;
  }
  if (entries.size() == 2 && flown[0] > 0 && flown[1] > 0 && !a.empty()) {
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
  md += a.empty()
            ? "\nFiles: `grid.csv` (a row per controller), `paired.md` and `paired.csv` (with "
              "two controllers or more), and per controller its campaign folder (runs.csv, "
              "summary.md, summary.json, envelope.csv, figures/).\n"
            : "\nFiles: `grid.csv` (every point of every controller), `figures/`, and per "
              "controller its campaign folder (runs.csv, summary.md, summary.json, "
              "envelope.csv).\n";
  return md;
}

}  // namespace afsmc::io
