#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "afsmc_io/campaign_record.hpp"
#include "afsmc_io/campaign_results.hpp"
#include "afsmc_io/sample_statistics.hpp"

namespace afsmc::io {

//! The statistics of a campaign's runs: counts of each outcome and, per metric of
//! campaign_metrics(), the summary over the finished runs (a diverged run's metrics describe a
//! truncated run and are left out; a rejected run has none).
struct CampaignSummary {
  std::int64_t completed = 0;  //!< records with an outcome other than not_run
  std::int64_t finished = 0, diverged = 0, bad_input = 0;
  std::int64_t acceptance_failed = 0;  //!< finished runs that fail the acceptance
  std::array<SampleSummary, kCampaignMetricCount> metrics{};
  std::vector<SampleSummary> drawn;  //!< per --vary argument, over the completed runs
};

//! Summarizes a campaign's results (runs not run are skipped).
[[nodiscard]] CampaignSummary summarize_campaign(const CampaignResults& results);

}  // namespace afsmc::io
