#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "afsmc/sim/run.hpp"

namespace afsmc::io {

//! How one run of a campaign ended.
enum class RunOutcome {
  not_run,    //!< never started (the campaign was interrupted first)
  finished,   //!< flew to the end of its duration
  diverged,   //!< stopped by the simulator's divergence check
  bad_input,  //!< its drawn scenario was rejected (e.g. a negative gain): never flown
};

[[nodiscard]] const char* to_string(RunOutcome outcome) noexcept;

//! A metric a campaign records per run: its runs.csv column, unit, what it is without its
//! channel and unit (a metric_fields() base, "final_error", or "final_state"), the channel it
//! belongs to (-1 for a plant state bounded at the end, AcceptanceSpec::FinalBound), and whether
//! it is a signed error (whose worst value is the one of largest magnitude) or a cost (worst =
//! largest).
struct CampaignMetric {
  std::string name;    //!< e.g. "depth_iae_m_s", "final_theta_deg"
  std::string unit;    //!< e.g. "m·s"
  std::string base;    //!< e.g. "iae", "final_error", "final_state"
  int channel = -1;    //!< index of the run's channel; -1: a final state
  std::string column;  //!< final_state: the bounded plant column, e.g. "theta"; else empty
  bool signed_error = false;

  friend bool operator==(const CampaignMetric&, const CampaignMetric&) = default;
};

//! The metrics of runs.csv of a campaign of `run`'s plant, in column order: per channel (e.g.
//! depth_, heading_) iae, settling_time, steady_state_error, actuator_variation,
//! high_frequency_power, saturation_fraction as metric_fields() reports them (angles in degrees,
//! the unit in the name: depth_iae_m_s, heading_iae_deg_s); then each channel's final error
//! reference − output (final_depth_error_m, final_heading_error_deg: ssa for angles); then each
//! plant state the acceptance bounds at the end (final_theta_deg: a cart–pole's pole angle).
[[nodiscard]] std::vector<CampaignMetric> campaign_metrics(const sim::Run& run);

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
  std::vector<double> metrics;     //!< one per campaign_metrics(); NaN where not available
  //! Each channel's output (SI: depth z [m], heading ψ [rad]) on the campaign's EnvelopeGrid;
  //! empty unless finished.
  std::vector<std::vector<double>> envelope;
};

}  // namespace afsmc::io
