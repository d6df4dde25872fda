#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace afsmc::io {

//! How one run of a campaign ended.
enum class RunOutcome {
  not_run,    //!< never started (the campaign was interrupted first)
  finished,   //!< flew to the end of its duration
  diverged,   //!< stopped by the simulator's divergence check
  bad_input,  //!< its drawn scenario was rejected (e.g. a negative gain): never flown
};

[[nodiscard]] const char* to_string(RunOutcome outcome) noexcept;

//! A metric a campaign records per run: its runs.csv column, unit, and whether it is a signed
//! error (whose worst value is the one of largest magnitude) or a cost (worst = largest).
struct CampaignMetric {
  const char* name;
  const char* unit;
  bool signed_error;
};

//! The channels a campaign records (the REMUS depth and heading; campaigns of other plants come
//! with them, see docs/architecture.md).
inline constexpr std::size_t kCampaignChannels = 2;
inline constexpr std::size_t kCampaignMetricsPerChannel = 6;
inline constexpr std::size_t kCampaignMetricCount = 2 * kCampaignMetricsPerChannel + 2;

//! The metrics of runs.csv, in column order: per channel (depth_, heading_) iae,
//! settling_time, steady_state_error, actuator_variation, high_frequency_power,
//! saturation_fraction as metric_fields() reports them (angles in degrees, the unit in the
//! name: depth_iae_m_s, heading_iae_deg_s), then the acceptance's final errors
//! final_depth_error_m (z_ref − z) and final_heading_error_deg (ssa(ψ_ref − ψ)).
[[nodiscard]] const std::array<CampaignMetric, kCampaignMetricCount>& campaign_metrics() noexcept;

//! What a campaign learns of one run: its outcome, metrics and the samples of its envelope. A
//! run's trajectory is reduced to this as soon as it ends, and the record to its columns in
//! CampaignResults.
struct RunRecord {
  std::int64_t index = 0;     //!< run index i, 0 … N−1
  std::int64_t seed = 0;      //!< its simulation.seed, run_seed(S, i)
  std::vector<double> drawn;  //!< one value per --vary argument, in command-line order
  RunOutcome outcome = RunOutcome::not_run;
  std::string reason;              //!< why it diverged or was rejected; empty otherwise
  bool acceptance_passed = false;  //!< afsmc::io::Acceptance::passed() of a finished run
  std::array<double, kCampaignMetricCount> metrics{};  //!< NaN where not available
  //! Depth z [m] and heading ψ [rad] on the campaign's EnvelopeGrid; empty unless finished.
  std::vector<double> envelope_z, envelope_psi;
};

}  // namespace afsmc::io
