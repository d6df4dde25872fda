#include "afsmc_io/campaign_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <system_error>

#include "afsmc_io/atomic_file.hpp"
#include "afsmc_io/campaign_seeds.hpp"
#include "afsmc_io/envelope.hpp"
#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {

//! A CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::vector<const RunRecord*> sorted_completed(std::span<const RunRecord> records) {
  std::vector<const RunRecord*> out;
  for (const RunRecord& r : records)
    if (r.outcome != RunOutcome::not_run) out.push_back(&r);
  std::sort(out.begin(), out.end(),
            [](const RunRecord* a, const RunRecord* b) { return a->index < b->index; });
  return out;
}

bool failed(const RunRecord& r) {
  return r.outcome == RunOutcome::diverged || r.outcome == RunOutcome::bad_input;
}

std::string summary_json_object(const SampleSummary& s) {
  return fmt::format(
      R"("count": {}, "missing": {}, "mean": {}, "std": {}, "min": {}, "p5": {}, "p50": {}, "p95": {}, "max": {})",
      s.count, s.missing, json_number(s.mean), json_number(s.std), json_number(s.min),
      json_number(s.p5), json_number(s.p50), json_number(s.p95), json_number(s.max));
}

constexpr const char* kSeedDerivation =
    "run i flies with simulation.seed = run_seed(S, i) = (output i+1 of SplitMix64 seeded with "
    "S) >> 1; --vary argument v of run i is drawn from the stream vary_seed(S, i, v) = output v+1 "
    "of SplitMix64 seeded with run_seed(S, i) XOR 0x6a09e667f3bcc908";

}  // namespace

std::string runs_csv(const Campaign& campaign, std::span<const RunRecord> records) {
  std::string out = "index,seed";
  for (const VaryKey& v : campaign.vary())
    out += "," + csv_field(v.key);
  out += ",status,failure_reason,acceptance_passed";
  for (const CampaignMetric& m : campaign_metrics())
    out += fmt::format(",{}", m.name);
  out += '\n';
  for (const RunRecord* r : sorted_completed(records)) {
    fmt::format_to(std::back_inserter(out), "{},{}", r->index, r->seed);
    for (const double d : r->drawn) {
      out += ',';
      append_number(out, d);
    }
    fmt::format_to(std::back_inserter(out), ",{},{},{}", to_string(r->outcome),
                   csv_field(r->reason), r->acceptance_passed ? 1 : 0);
    for (const double m : r->metrics) {
      out += ',';
      append_number(out, m);
    }
    out += '\n';
  }
  return out;
}

std::string summary_json(const Campaign& campaign, std::span<const RunRecord> records,
                         const CampaignSummary& summary, const CampaignExecution& execution) {
  const CampaignOptions& o = campaign.options();
  std::string out = "{\n";
  out += fmt::format("  \"scenario\": {},\n", quoted_string(campaign.name()));
  out += fmt::format("  \"scenario_file\": {},\n", quoted_string(o.scenario_file.string()));
  out += fmt::format("  \"runs\": {},\n  \"completed\": {},\n  \"interrupted\": {},\n", o.runs,
                     summary.completed, execution.interrupted ? "true" : "false");
  out += fmt::format("  \"seed\": {},\n  \"seed_derivation\": {},\n", campaign.seed(),
                     quoted_string(kSeedDerivation));
  out += fmt::format("  \"threads\": {},\n  \"processes\": {},\n  \"wall_time_s\": {},\n",
                     execution.threads, execution.processes, json_number(execution.wall_time_s));
  out += "  \"vary\": [";
  for (std::size_t v = 0; v < campaign.vary().size(); ++v) {
    const VaryKey& k = campaign.vary()[v];
    out +=
        fmt::format("{}\n    {{\"key\": {}, \"distribution\": {}, \"drawn\": {{{}}}}}",
                    v ? "," : "", quoted_string(k.key), quoted_string(k.distribution.to_string()),
                    summary_json_object(summary.drawn[v]));
  }
  out += campaign.vary().empty() ? "],\n" : "\n  ],\n";
  out += "  \"set\": [";
  for (std::size_t i = 0; i < o.sets.size(); ++i)
    out += (i ? ", " : "") + quoted_string(o.sets[i]);
  out += "],\n";
  out += fmt::format(
      "  \"outcomes\": {{\"finished\": {}, \"diverged\": {}, \"bad_input\": {}, "
      "\"acceptance_passed\": {}, \"acceptance_failed\": {}}},\n",
      summary.finished, summary.diverged, summary.bad_input,
      summary.finished - summary.acceptance_failed, summary.acceptance_failed);
  out += fmt::format("  \"failures\": {},\n",
                     summary.diverged + summary.bad_input + summary.acceptance_failed);
  out += "  \"metrics_over\": \"finished runs\",\n  \"metrics\": {";
  const auto& metrics = campaign_metrics();
  for (std::size_t m = 0; m < kCampaignMetricCount; ++m) {
    const SampleSummary& s = summary.metrics[m];
    out += fmt::format("{}\n    {}: {{\"unit\": {}, {}, \"worst\": {}, \"worst_run\": {}}}",
                       m ? "," : "", quoted_string(metrics[m].name), quoted_string(metrics[m].unit),
                       summary_json_object(s), json_number(s.worst),
                       s.worst_index >= 0 ? fmt::format("{}", s.worst_index) : "null");
  }
  out += "\n  },\n  \"failed_runs\": [";
  bool first = true;
  for (const RunRecord* r : sorted_completed(records)) {
    if (!failed(*r) && !(r->outcome == RunOutcome::finished && !r->acceptance_passed)) continue;
    out += fmt::format(
        "{}\n    {{\"index\": {}, \"seed\": {}, \"status\": {}, \"acceptance_passed\": {}, "
        "\"reason\": {}}}",
        first ? "" : ",", r->index, r->seed, quoted_string(to_string(r->outcome)),
        r->acceptance_passed ? "true" : "false",
        quoted_string(r->reason.empty() ? "acceptance failed" : r->reason));
    first = false;
  }
  out += first ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

std::string summary_markdown(const Campaign& campaign, std::span<const RunRecord> records,
                             const CampaignSummary& summary, const CampaignExecution& execution) {
  const CampaignOptions& o = campaign.options();
  std::string md = fmt::format("# afsmc campaign: {}\n\n", md_cell(campaign.name()));
  if (execution.interrupted)
    md += fmt::format(
        "**Interrupted** (SIGINT): {} of {} runs completed; the tables cover those.\n\n",
        summary.completed, o.runs);
  md += fmt::format(
      "- scenario file: `{}`\n- runs: {} ({} completed), seed S = {}; run i flies with "
      "simulation.seed = run_seed(S, i) (docs/performance.md)\n- threads: {} per process, "
      "processes: {}, wall time: {:.2f} s\n",
      o.scenario_file.string(), o.runs, summary.completed, campaign.seed(), execution.threads,
      execution.processes, execution.wall_time_s);
  for (const std::string& s : o.sets)
    md += fmt::format("- `--set {}`\n", md_cell(s));
  if (!campaign.vary().empty()) {
    md +=
        "\n| varied key | distribution | drawn mean | std | min | max "
        "|\n|---|---|---|---|---|---|\n";
    for (std::size_t v = 0; v < campaign.vary().size(); ++v) {
      const SampleSummary& d = summary.drawn[v];
      md += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", campaign.vary()[v].key,
                        campaign.vary()[v].distribution.to_string(), md_number(d.mean),
                        md_number(d.std), md_number(d.min), md_number(d.max));
    }
  }
  md += fmt::format(
      "\n| outcome | runs |\n|---|---|\n| finished | {} |\n| of which acceptance passed | {} |\n"
      "| of which acceptance failed | {} |\n| diverged | {} |\n| bad input | {} |\n",
      summary.finished, summary.finished - summary.acceptance_failed, summary.acceptance_failed,
      summary.diverged, summary.bad_input);
  md +=
      "\nMetrics over the finished runs (SI units, radians; `missing`: runs without a value, "
      "e.g. never settled; worst: largest, or largest magnitude for signed errors).\n\n"
      "| metric | unit | n | missing | mean | std | p5 | p50 | p95 | worst | worst run |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto& metrics = campaign_metrics();
  for (std::size_t m = 0; m < kCampaignMetricCount; ++m) {
    const SampleSummary& s = summary.metrics[m];
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", metrics[m].name,
                      metrics[m].unit, s.count, s.missing, md_number(s.mean), md_number(s.std),
                      md_number(s.p5), md_number(s.p50), md_number(s.p95), md_number(s.worst),
                      s.worst_index >= 0 ? fmt::format("{}", s.worst_index) : "—");
  }
  std::vector<const RunRecord*> failures;
  for (const RunRecord* r : sorted_completed(records))
    if (failed(*r)) failures.push_back(r);
  if (!failures.empty()) {
    md += fmt::format(
        "\n## Failed runs ({})\n\n| run | seed | status | reason |\n|---|---|---|---|\n",
        failures.size());
    constexpr std::size_t kListed = 50;
    for (std::size_t i = 0; i < std::min(failures.size(), kListed); ++i)
      md += fmt::format("| {} | {} | {} | {} |\n", failures[i]->index, failures[i]->seed,
                        to_string(failures[i]->outcome), md_cell(failures[i]->reason));
    if (failures.size() > kListed)
      md += fmt::format("\n… and {} more: see runs.csv.\n", failures.size() - kListed);
  }
  md +=
      "\nFiles: `runs.csv` (one row per run), `summary.json`, `envelope.csv`, `figures/` "
      "(histograms_depth, histograms_heading, envelope_depth, envelope_heading).\n";
  return md;
}

std::string envelope_csv(const Campaign& campaign, std::span<const RunRecord> records) {
  std::vector<const std::vector<double>*> z, psi;
  for (const RunRecord* r : sorted_completed(records))
    if (r->outcome == RunOutcome::finished) {
      z.push_back(&r->envelope_z);
      psi.push_back(&r->envelope_psi);
    }
  if (z.empty()) return {};
  const std::size_t points = campaign.grid().t.size();
  const EnvelopeBands bz = envelope_bands(z, points), bpsi = envelope_bands(psi, points);
  std::string out = "t,z_min,z_p5,z_p50,z_p95,z_max,psi_min,psi_p5,psi_p50,psi_p95,psi_max,runs\n";
  for (std::size_t j = 0; j < points; ++j) {
    append_number(out, campaign.grid().t[j]);
    for (const EnvelopeBands* b : {&bz, &bpsi})
      for (const std::vector<double>* v : {&b->min, &b->p5, &b->p50, &b->p95, &b->max}) {
        out += ',';
        append_number(out, (*v)[j]);
      }
    fmt::format_to(std::back_inserter(out), ",{}\n", bz.count[j]);
  }
  return out;
}

namespace {

//! The terminal loop every figure script ends with: PNG and SVG, 1000×600 (or `size`).
std::string both_terminals(std::string_view name, std::string_view body,
                           std::string_view size = "1000,600") {
  return fmt::format(
      "do for [ext in 'png svg'] {{\n"
      "  if (ext eq 'png') {{ set terminal pngcairo size {1} noenhanced font 'Sans,11' }} "
      "else {{ set terminal svg size {1} dynamic noenhanced font 'Sans,11' background rgb "
      "'white' }}\n"
      "  set output '{0}.'.ext\n{2}  set output\n}}\n",
      name, size, body);
}

std::string gp_text(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '\'')
      out += "''";
    else if (static_cast<unsigned char>(c) >= 0x20)
      out += c;
  }
  return out;
}

//! One histogram panel's data block ($NAME) and plot commands.
struct Panel {
  std::string data;  // "$name << EOD … EOD"
  std::string plot;  // settings + plot command
};

Panel histogram_panel(const CampaignMetric& metric, std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  Panel p;
  const std::string block = fmt::format("${}", metric.name);
  const std::string label = fmt::format("{} [{}]", metric.name, metric.unit);
  if (values.empty()) {
    p.plot = fmt::format(
        "  set title '{}'\n  set xrange [0:1]\n  set yrange [0:1]\n  set label 1 'no value' at "
        "graph 0.5,0.5 center\n  plot 2 notitle\n  unset label 1\n  set autoscale\n",
        gp_text(label));
    return p;
  }
  std::sort(values.begin(), values.end());
  const double lo = values.front(), hi = values.back();
  const auto n = values.size();
  const std::size_t bins =
      hi > lo ? std::clamp<std::size_t>(
                    static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n)))), 5, 40)
              : 1;
  const double width =
      hi > lo ? (hi - lo) / static_cast<double>(bins) : std::max(std::abs(lo) * 0.05, 1e-12);
  std::vector<std::int64_t> counts(bins, 0);
  for (const double v : values) {
    auto b = hi > lo ? static_cast<std::size_t>((v - lo) / width) : 0;
    ++counts[std::min(b, bins - 1)];
  }
  p.data = block + " << EOD\n";
  for (std::size_t b = 0; b < bins; ++b) {
    const double centre = hi > lo ? lo + (static_cast<double>(b) + 0.5) * width : lo;
    fmt::format_to(std::back_inserter(p.data), "{} {}\n", centre, counts[b]);
  }
  p.data += "EOD\n";
  p.plot = fmt::format(
      "  set title '{}'\n  set boxwidth {} absolute\n  set yrange [0:*]\n"
      "  plot {} using 1:2 with boxes lc rgb '#0060ad' notitle\n",
      gp_text(label), width, block);
  return p;
}

std::string histogram_script(std::string_view name, std::string_view channel,
                             const std::string& title, std::span<const RunRecord* const> finished,
                             std::span<const std::size_t> metric_indices) {
  std::string data, plots;
  for (const std::size_t m : metric_indices) {
    std::vector<double> values;
    for (const RunRecord* r : finished)
      values.push_back(r->metrics[m]);
    Panel p = histogram_panel(campaign_metrics()[m], std::move(values));
    data += p.data;
    plots += p.plot;
  }
  std::string s = fmt::format(
      "# afsmc campaign figure '{0}': histograms of the {1} metrics over {2} finished runs.\n"
      "# Run from this directory: gnuplot {0}.gp\nset encoding utf8\n{3}"
      "set style fill solid 0.6 border lc rgb '#003060'\nset grid ytics\nset ylabel 'runs'\n"
      "set format x '%.3g'\nset xtics rotate by -30 left font ',9'\n",
      name, channel, finished.size(), data);
  s += both_terminals(
      name,
      fmt::format("  set multiplot layout 2,4 title '{}: {} metrics, {} finished runs'\n{}"
                  "  unset multiplot\n",
                  gp_text(title), channel, finished.size(), plots),
      "1600,800");
  return s;
}

std::string envelope_script(std::string_view name, std::string_view quantity,
                            std::string_view ylabel, std::string_view column,
                            std::string_view scale, std::string_view settings,
                            const std::string& title, std::size_t finished) {
  const auto c = [&](std::string_view suffix) {
    return fmt::format("(column(\"{}_{}\"){})", column, suffix, scale);
  };
  std::string s = fmt::format(
      "# afsmc campaign figure '{0}': {1} of every finished run vs time: min–max and p5–p95 "
      "bands, median. Run from this directory: gnuplot {0}.gp\n"
      "set encoding utf8\nset datafile separator ','\nset datafile columnheaders\n"
      "set title '{2}: {1}, {3} finished runs' noenhanced\nset xlabel 'time t [s]'\n"
      "set ylabel '{4}' noenhanced\nset grid\nset key outside right top noenhanced\n"
      "set autoscale xfix\n{5}",
      name, quantity, gp_text(title), finished, ylabel, settings);
  s += both_terminals(
      name, fmt::format("  plot '../envelope.csv' using (column(\"t\")):{}:{} with filledcurves "
                        "fc rgb '#c6dbef' title 'min–max', \\\n"
                        "       '' using (column(\"t\")):{}:{} with filledcurves fc rgb "
                        "'#6baed6' title 'p5–p95', \\\n"
                        "       '' using (column(\"t\")):{} with lines lw 2 lc rgb '#08306b' "
                        "title 'median'\n",
                        c("min"), c("max"), c("p5"), c("p95"), c("p50")));
  return s;
}

}  // namespace

std::vector<FigureScript> campaign_figure_scripts(const Campaign& campaign,
                                                  std::span<const RunRecord> records) {
  std::vector<const RunRecord*> finished;
  for (const RunRecord* r : sorted_completed(records))
    if (r->outcome == RunOutcome::finished) finished.push_back(r);
  const std::size_t depth[] = {0, 1, 2, 3, 4, 5, 12};
  const std::size_t heading[] = {6, 7, 8, 9, 10, 11, 13};
  std::vector<FigureScript> scripts;
  scripts.push_back({"histograms_depth", histogram_script("histograms_depth", "depth",
                                                          campaign.name(), finished, depth)});
  scripts.push_back({"histograms_heading", histogram_script("histograms_heading", "heading",
                                                            campaign.name(), finished, heading)});
  if (!finished.empty()) {
    scripts.push_back(
        {"envelope_depth",
         envelope_script("envelope_depth", "depth", "depth z [m] (positive down)", "z", "",
                         "set yrange [*:*] reverse\n", campaign.name(), finished.size())});
    scripts.push_back({"envelope_heading",
                       envelope_script("envelope_heading", "heading", "heading psi [deg]", "psi",
                                       "*180/pi", "", campaign.name(), finished.size())});
  }
  return scripts;
}

FigureReport write_campaign_outputs(const std::filesystem::path& dir, const Campaign& campaign,
                                    std::span<const RunRecord> records,
                                    const CampaignExecution& execution, bool figures) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
  const CampaignSummary summary = summarize_campaign(records, campaign.vary().size());
  write_file_atomically(dir / "runs.csv", runs_csv(campaign, records));
  write_file_atomically(dir / "summary.json", summary_json(campaign, records, summary, execution));
  write_file_atomically(dir / "summary.md",
                        summary_markdown(campaign, records, summary, execution));
  const std::string envelope = envelope_csv(campaign, records);
  if (!envelope.empty()) {
    write_file_atomically(dir / "envelope.csv", envelope);
  } else {
    std::filesystem::remove(dir / "envelope.csv", ec);  // a stale one must not pass for this
  }
  if (!figures) return {};
  return render_figure_scripts(dir / "figures", campaign_figure_scripts(campaign, records));
}

}  // namespace afsmc::io
