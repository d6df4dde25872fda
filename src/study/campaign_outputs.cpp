#include "afsmc_io/campaign_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <system_error>

#include "afsmc/math/angle.hpp"
#include "afsmc_io/atomic_file.hpp"
#include "afsmc_io/buffered_file.hpp"
#include "afsmc_io/campaign_seeds.hpp"
#include "afsmc_io/envelope.hpp"
#include "afsmc_io/metric_fields.hpp"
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

bool failed(const RunRecord& r) {
  return r.outcome == RunOutcome::diverged || r.outcome == RunOutcome::bad_input;
}

std::string summary_json_object(const SampleSummary& s) {
  return fmt::format(
      R"("count": {}, "missing": {}, "mean": {}, "mean_ci95": [{}, {}], "std": {}, "min": {}, "p5": {}, "p50": {}, "p95": {}, "max": {})",
      s.count, s.missing, json_number(s.mean), json_number(s.ci95_lo), json_number(s.ci95_hi),
      json_number(s.std), json_number(s.min), json_number(s.p5), json_number(s.p50),
      json_number(s.p95), json_number(s.max));
}

constexpr const char* kSeedDerivation =
    "run i flies with simulation.seed = run_seed(S, i) = (output i+1 of SplitMix64 seeded with "
    "S) >> 1; --vary argument v of run i is drawn from the stream vary_seed(S, i, v) = output v+1 "
    "of SplitMix64 seeded with run_seed(S, i) XOR 0x6a09e667f3bcc908";

}  // namespace

std::string vary_column(std::string_view key) {
  std::string c(key);
  std::replace(c.begin(), c.end(), '.', '_');
  return c;
}

void runs_csv(const Campaign& campaign, const CampaignResults& results,
              const std::function<void(std::string_view)>& emit) {
  std::string out = "index,seed";
  for (const VaryKey& v : campaign.vary())
    out += "," + csv_field(vary_column(v.key));
  out += ",status,failure_reason,acceptance_passed";
  for (const CampaignMetric& m : campaign.metrics())
    out += fmt::format(",{}", m.name);
  out += '\n';
  results.for_each([&](const RunRecord& r) {
    fmt::format_to(std::back_inserter(out), "{},{}", r.index, r.seed);
    for (const double d : r.drawn) {
      out += ',';
      append_number(out, d);
    }
    fmt::format_to(std::back_inserter(out), ",{},{},{}", to_string(r.outcome), csv_field(r.reason),
                   r.acceptance_passed ? 1 : 0);
    for (const double m : r.metrics) {
      out += ',';
      append_number(out, m);
    }
    out += '\n';
    if (out.size() >= (std::size_t{1} << 18)) {
      emit(out);
      out.clear();
    }
  });
  emit(out);
}

std::string runs_csv(const Campaign& campaign, const CampaignResults& results) {
  std::string all;
  runs_csv(campaign, results, [&](std::string_view part) { all += part; });
  return all;
}

std::string summary_json(const Campaign& campaign, const CampaignResults& results,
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
    std::string bins;
    if (v < summary.pass_rate.size())
      for (const PassRateBin& b : summary.pass_rate[v])
        bins += fmt::format(
            "{}{{\"lo\": {}, \"hi\": {}, \"runs\": {}, \"passed\": {}, \"diverged\": {}, "
            "\"bad_input\": {}}}",
            bins.empty() ? "" : ", ", json_number(b.lo), json_number(b.hi), b.runs, b.passed,
            b.diverged, b.bad_input);
    out += fmt::format(
        "{}\n    {{\"key\": {}, \"distribution\": {}, \"drawn\": {{{}}}, \"pass_rate\": [{}]}}",
        v ? "," : "", quoted_string(k.key), quoted_string(k.distribution.to_string()),
        summary_json_object(summary.drawn[v]), bins);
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
  const auto& metrics = campaign.metrics();
  for (std::size_t m = 0; m < metrics.size() && m < summary.metrics.size(); ++m) {
    const SampleSummary& s = summary.metrics[m];
    out += fmt::format("{}\n    {}: {{\"unit\": {}, {}, \"worst\": {}, \"worst_run\": {}}}",
                       m ? "," : "", quoted_string(metrics[m].name), quoted_string(metrics[m].unit),
                       summary_json_object(s), json_number(s.worst),
                       s.worst_index >= 0 ? fmt::format("{}", s.worst_index) : "null");
  }
  // The first kFailedRunsListed failed runs (runs.csv has every run): summary.json stays small
  // whatever N (10⁶ failed runs would be ≈ 100 MB of JSON).
  constexpr std::int64_t kFailedRunsListed = 1000;
  const std::int64_t failures = summary.diverged + summary.bad_input + summary.acceptance_failed;
  out += fmt::format("\n  }},\n  \"failed_runs_listed\": {},\n  \"failed_runs\": [",
                     std::min(failures, kFailedRunsListed));
  bool first = true;
  std::int64_t listed = 0;
  results.for_each([&](const RunRecord& r) {
    if (!failed(r) && !(r.outcome == RunOutcome::finished && !r.acceptance_passed)) return;
    if (listed++ >= kFailedRunsListed) return;
    out += fmt::format(
        "{}\n    {{\"index\": {}, \"seed\": {}, \"status\": {}, \"acceptance_passed\": {}, "
        "\"reason\": {}}}",
        first ? "" : ",", r.index, r.seed, quoted_string(to_string(r.outcome)),
        r.acceptance_passed ? "true" : "false",
        quoted_string(r.reason.empty() ? "acceptance failed" : r.reason));
    first = false;
  });
  out += first ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

std::string summary_markdown(const Campaign& campaign, const CampaignResults& results,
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
      "\nMetrics over the finished runs (angles in degrees, the unit in each name; `missing`: "
      "runs without a value, "
      "e.g. never settled; worst: largest, or largest magnitude for signed errors).\n\n"
      "| metric | unit | n | missing | mean | 95 % interval of the mean | std | p5 | p50 | p95 | "
      "worst | worst run |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto& metrics = campaign.metrics();
  for (std::size_t m = 0; m < metrics.size() && m < summary.metrics.size(); ++m) {
    const SampleSummary& s = summary.metrics[m];
    md += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", metrics[m].name,
        metrics[m].unit, s.count, s.missing, md_number(s.mean),
        s.count > 1 ? fmt::format("[{}, {}]", md_number(s.ci95_lo), md_number(s.ci95_hi))
                    : std::string("—"),
        md_number(s.std), md_number(s.p5), md_number(s.p50), md_number(s.p95), md_number(s.worst),
        s.worst_index >= 0 ? fmt::format("{}", s.worst_index) : "—");
  }
  for (std::size_t v = 0; v < summary.pass_rate.size(); ++v) {
    const VaryKey& k = campaign.vary()[v];
    const bool choice = k.distribution.kind == Distribution::Kind::choice;
    md += fmt::format(
        "\n## Pass rate by `{}`\n\n| {} | runs | passed | pass rate | diverged | rejected "
        "|\n|---|---|---|---|---|---|\n",
        md_cell(k.key), choice ? "value" : "drawn in");
    const auto& bins = summary.pass_rate[v];
    for (std::size_t b = 0; b < bins.size(); ++b) {
      const PassRateBin& x = bins[b];
      const std::string range = choice ? md_number(x.lo)
                                       : fmt::format("[{}, {}{}", md_number(x.lo), md_number(x.hi),
                                                     b + 1 == bins.size() ? "]" : ")");
      md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", range, x.runs, x.passed,
                        x.runs > 0 ? fmt::format("{:.1f} %", 100.0 * static_cast<double>(x.passed) /
                                                                 static_cast<double>(x.runs))
                                   : "—",
                        x.diverged, x.bad_input);
    }
  }
  // Every run that did not pass: diverged, rejected, or finished outside the acceptance.
  const std::int64_t failures = summary.diverged + summary.bad_input + summary.acceptance_failed;
  if (failures > 0) {
    std::string head = "| run | seed |", rule = "|---|---|";
    for (const VaryKey& k : campaign.vary()) {
      head += fmt::format(" `{}` |", md_cell(k.key));
      rule += "---|";
    }
    md += fmt::format("\n## Failed runs ({})\n\n{} status | reason |\n{}---|---|\n", failures, head,
                      rule);
    constexpr std::int64_t kListed = 50;
    std::int64_t listed = 0;
    results.for_each([&](const RunRecord& r) {
      const bool not_passed =
          failed(r) || (r.outcome == RunOutcome::finished && !r.acceptance_passed);
      if (!not_passed || listed == kListed) return;
      std::string drawn;
      for (const double x : r.drawn)
        drawn += fmt::format(" {} |", md_number(x));
      md += fmt::format("| {} | {} |{} {} | {} |\n", r.index, r.seed, drawn, to_string(r.outcome),
                        md_cell(r.reason.empty() ? "acceptance failed" : r.reason));
      ++listed;
    });
    if (failures > kListed)
      md += fmt::format("\n… and {} more: see runs.csv.\n", failures - kListed);
  }
  std::string figures;
  for (const char* kind : {"histograms", "envelope"})
    for (const sim::ChannelSpec& channel : campaign.channels())
      figures += fmt::format("{}{}_{}", figures.empty() ? "" : ", ", kind, channel.name);
  md += fmt::format(
      "\nFiles: `runs.csv` (one row per run), `summary.json`, `envelope.csv`, `figures/` ({}).\n",
      figures);
  return md;
}

std::string envelope_column(const sim::ChannelSpec& channel) {
  return fmt::format("{}_{}", channel.output, unit_in_name(output_unit(channel)));
}

std::string envelope_csv(const Campaign& campaign, const CampaignResults& results) {
  const EnvelopeAccumulator& e = results.envelope();
  if (e.runs() == 0) return {};
  const std::size_t points = campaign.grid().t.size();
  const std::vector<sim::ChannelSpec>& channels = campaign.channels();
  std::vector<EnvelopeBands> bands;
  std::string out = "t";
  for (std::size_t c = 0; c < channels.size(); ++c) {
    bands.push_back(e.bands(c));
    for (const char* q : {"min", "p5", "p50", "p95", "max"})
      out += fmt::format(",{}_{}", envelope_column(channels[c]), q);
  }
  out += ",runs,quantile_runs\n";
  for (std::size_t j = 0; j < points; ++j) {
    append_number(out, campaign.grid().t[j]);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const EnvelopeBands& b = bands[c];
      for (const std::vector<double>* v : {&b.min, &b.p5, &b.p50, &b.p95, &b.max}) {
        out += ',';
        append_number(out, channels[c].angle ? rad2deg((*v)[j]) : (*v)[j]);  // angles in degrees
      }
    }
    // Runs with a value at t (min and max are over them), and those the quantiles are over.
    fmt::format_to(std::back_inserter(out), ",{},{}\n", bands.front().count[j],
                   bands.front().quantile_count[j]);
  }
  return out;
}

void write_campaign_outputs(const std::filesystem::path& dir, const Campaign& campaign,
                            const CampaignResults& results, const CampaignExecution& execution) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
  const CampaignSummary summary = summarize_campaign(results, campaign.vary());
  {
    BufferedFile runs(dir / "runs.csv");
    runs_csv(campaign, results, [&](std::string_view part) { runs.write(part); });
    runs.finish();
  }
  write_file_atomically(dir / "summary.json", summary_json(campaign, results, summary, execution));
  write_file_atomically(dir / "summary.md",
                        summary_markdown(campaign, results, summary, execution));
  const std::string envelope = envelope_csv(campaign, results);
  if (!envelope.empty()) {
    write_file_atomically(dir / "envelope.csv", envelope);
  } else {
    std::filesystem::remove(dir / "envelope.csv", ec);  // a stale one must not pass for this
  }
}

}  // namespace afsmc::io
