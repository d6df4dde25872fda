#include "afsmc_io/campaign_summary.hpp"

#include <algorithm>

namespace afsmc::io {

namespace {

// The empty bins of one key: a choice's values, else kPassRateBins over [lo, hi].
std::vector<PassRateBin> empty_bins(const Distribution& d, double lo, double hi) {
  std::vector<PassRateBin> bins;
  if (d.kind == Distribution::Kind::choice) {
    std::vector<double> values = d.parameters;
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    for (const double v : values)
      bins.push_back({v, v});
    return bins;
  }
  if (d.kind == Distribution::Kind::uniform) {
    lo = d.parameters[0];
    hi = d.parameters[1];
  }
  if (!(hi > lo)) return {PassRateBin{lo, hi}};
  for (int b = 0; b < kPassRateBins; ++b)
    bins.push_back({lo + (hi - lo) * b / kPassRateBins, lo + (hi - lo) * (b + 1) / kPassRateBins});
  bins.back().hi = hi;
  return bins;
}

// The bin of x: the last whose lo ≤ x (the first bin for x below every lo).
PassRateBin& bin_of(std::vector<PassRateBin>& bins, double x) {
  auto it = std::upper_bound(bins.begin(), bins.end(), x,
                             [](double v, const PassRateBin& b) { return v < b.lo; });
  return it == bins.begin() ? bins.front() : *(it - 1);
}

}  // namespace

CampaignSummary summarize_campaign(const CampaignResults& results, std::span<const VaryKey> vary) {
  CampaignSummary s;
  const std::size_t vary_count = results.vary_count();
  // Sized exactly (memory per run is the point of CampaignResults): count first.
  std::size_t completed = 0;
  results.for_each([&](const RunRecord&) { ++completed; });
  std::vector<std::int64_t> completed_index;
  completed_index.reserve(completed);
  std::vector<std::vector<double>> drawn(vary_count);
  for (auto& d : drawn)
    d.reserve(completed);
  results.for_each([&](const RunRecord& r) {
    ++s.completed;
    completed_index.push_back(r.index);
    for (std::size_t v = 0; v < vary_count; ++v)
      drawn[v].push_back(r.drawn[v]);
    switch (r.outcome) {
      case RunOutcome::finished:
        ++s.finished;
        if (!r.acceptance_passed) ++s.acceptance_failed;
        break;
      case RunOutcome::diverged:
        ++s.diverged;
        break;
      case RunOutcome::bad_input:
        ++s.bad_input;
        break;
      case RunOutcome::not_run:
        break;
    }
  });
  std::vector<std::int64_t> finished_index;
  for (const CampaignMetric& metric : results.metrics()) {
    const std::vector<double> values = results.finished_metric(s.metrics.size(), &finished_index);
    s.metrics.push_back(summarize(values, finished_index, metric.signed_error));
  }
  for (std::size_t v = 0; v < vary_count; ++v)
    s.drawn.push_back(summarize(drawn[v], completed_index, false));
  if (vary.size() != vary_count) return s;
  for (std::size_t v = 0; v < vary_count; ++v)
    s.pass_rate.push_back(empty_bins(vary[v].distribution, s.drawn[v].min, s.drawn[v].max));
  results.for_each([&](const RunRecord& r) {
    for (std::size_t v = 0; v < vary_count; ++v) {
      PassRateBin& b = bin_of(s.pass_rate[v], r.drawn[v]);
      ++b.runs;
      b.passed += r.outcome == RunOutcome::finished && r.acceptance_passed ? 1 : 0;
      b.diverged += r.outcome == RunOutcome::diverged ? 1 : 0;
      b.bad_input += r.outcome == RunOutcome::bad_input ? 1 : 0;
    }
  });
  return s;
}

}  // namespace afsmc::io
