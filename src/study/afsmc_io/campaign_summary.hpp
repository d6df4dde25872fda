#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "afsmc_io/campaign_record.hpp"
#include "afsmc_io/campaign_results.hpp"
#include "afsmc_io/distribution.hpp"
#include "afsmc_io/sample_statistics.hpp"

namespace afsmc::io {

//! The runs whose drawn value of one --vary key fell in [lo, hi) (the last bin of a key closed:
//! [lo, hi]; a choice value: lo = hi = the value), by outcome.
struct PassRateBin {
  double lo = 0, hi = 0;
  std::int64_t runs = 0;    //!< completed runs in the bin
  std::int64_t passed = 0;  //!< finished with the acceptance passed
  std::int64_t diverged = 0, bad_input = 0;
};

//! The statistics of a campaign's runs: counts of each outcome and, per metric of its
//! CampaignResults::metrics(), the summary over the finished runs (a diverged run's metrics
//! describe a truncated run and are left out; a rejected run has none).
struct CampaignSummary {
  std::int64_t completed = 0;  //!< records with an outcome other than not_run
  std::int64_t finished = 0, diverged = 0, bad_input = 0;
  std::int64_t acceptance_failed = 0;  //!< finished runs that fail the acceptance
  std::vector<SampleSummary> metrics;  //!< per CampaignResults::metrics()
  std::vector<SampleSummary> drawn;    //!< per --vary argument, over the completed runs
  //! Per --vary argument (when summarize_campaign is given the keys): the pass rate by drawn
  //! value: one bin per value of a choice, kPassRateBins equal bins over [a, b] of a uniform
  //! and over the drawn range of a normal.
  std::vector<std::vector<PassRateBin>> pass_rate;
};

inline constexpr int kPassRateBins = 10;

//! Summarizes a campaign's results (runs not run are skipped); with the campaign's --vary keys
//! (in results' order) also the pass rate by drawn value.
[[nodiscard]] CampaignSummary summarize_campaign(const CampaignResults& results,
                                                 std::span<const VaryKey> vary = {});

}  // namespace afsmc::io
