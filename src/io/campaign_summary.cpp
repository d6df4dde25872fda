#include "afsmc_io/campaign_summary.hpp"

namespace afsmc::io {

CampaignSummary summarize_campaign(const CampaignResults& results) {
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
  const auto& metrics = campaign_metrics();
  std::vector<std::int64_t> finished_index;
  for (std::size_t m = 0; m < kCampaignMetricCount; ++m) {
    const std::vector<double> values = results.finished_metric(m, &finished_index);
    s.metrics[m] = summarize(values, finished_index, metrics[m].signed_error);
  }
  for (std::size_t v = 0; v < vary_count; ++v)
    s.drawn.push_back(summarize(drawn[v], completed_index, false));
  return s;
}

}  // namespace afsmc::io
