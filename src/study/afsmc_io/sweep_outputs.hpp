#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_results.hpp"
#include "afsmc_io/sample_statistics.hpp"

namespace afsmc::io {

//! One controller of a sweep: its grid campaign and what it flew.
struct SweepEntry {
  std::string controller;  //!< as given to --controllers, e.g. "afsmc" or "smc/pid"
  const Campaign* campaign = nullptr;
  const CampaignResults* results = nullptr;
  //! The sweep was interrupted before this controller's campaign ended (or began): its cells
  //! without a run are not flown, and every output says so.
  bool interrupted = false;
};

//! One cell of a sweep's grid for one controller: the grid point, its runs (its realizations) by
//! outcome, and per reported metric of the cell's metric columns the mean over its finished runs
//! (NaN when none has a value).
struct SweepCell {
  std::vector<double> point;  //!< one value per grid axis
  std::int64_t runs = 0, passed = 0, finished = 0, diverged = 0, bad_input = 0;
  std::vector<double> means;  //!< one per sweep_metrics(campaign)
};

//! The metrics grid.csv reports per cell (runs.csv names): the IAE of every channel, then their
//! actuator (fin) variation, e.g. depth_iae_m_s, heading_iae_deg_s,
//! depth_actuator_variation_deg_per_s, heading_actuator_variation_deg_per_s.
[[nodiscard]] std::vector<std::string> sweep_metrics(const Campaign& campaign);

//! The cells of a grid campaign, in run order (the first axis slowest).
[[nodiscard]] std::vector<SweepCell> sweep_cells(const Campaign& campaign,
                                                 const CampaignResults& results);

//! grid.csv: one row per controller and cell: controller, the grid keys (dots as in the keys),
//! runs, passed, pass_rate, finished, diverged, bad_input, the sweep_metrics() means. An
//! interrupted controller's cells that flew no run have no row.
[[nodiscard]] std::string sweep_grid_csv(const std::vector<SweepEntry>& entries);

//! envelope.md: per controller the pass rate over the grid (a table: the first axis down, the
//! second across), and its passing envelope — per value of the first axis, the range of the
//! second over which every realization passed (one axis: the passing values as ranges). An
//! interrupted sweep says so first, and which controllers never flew; points not flown are "—".
[[nodiscard]] std::string sweep_envelope_markdown(const std::string& scenario,
                                                  const std::vector<SweepEntry>& entries);

//! paired.csv: every controller after the first against the first (its baseline), flown on the
//! same realizations: per sweep metric, over the pairs of runs both finished, each side's mean
//! and the mean difference (controller − baseline) with their 95 % intervals and Wilcoxon's
//! signed-rank p — pooled over the whole grid (scope "pooled", the grid columns empty) and per
//! grid point (scope "point"). Columns: scope, controller, baseline, the grid keys, metric,
//! pairs, passed, baseline_passed (of the pairs' realizations, within the acceptance), mean,
//! mean_ci95_lo, mean_ci95_hi, baseline_mean, baseline_ci95_lo, baseline_ci95_hi, difference,
//! difference_ci95_lo, difference_ci95_hi, wilcoxon_p. Empty for a single controller.
[[nodiscard]] std::string sweep_paired_csv(const std::vector<SweepEntry>& entries);

//! paired.md: the pooled rows of paired.csv as one table per controller against the baseline.
[[nodiscard]] std::string sweep_paired_markdown(const std::string& scenario,
                                                const std::vector<SweepEntry>& entries);

//! The grid axes of a sweep's campaign: the points of its first grid_axes() keys.
[[nodiscard]] std::vector<const std::vector<double>*> sweep_axes(const Campaign& campaign);
//! A cell's pass rate: passed / runs (NaN without runs).
[[nodiscard]] double pass_rate(const SweepCell& cell);
//! The runs an entry flew.
[[nodiscard]] std::int64_t flown_runs(const SweepEntry& entry);
//! Throws std::invalid_argument unless the entry has a grid campaign and its results.
void check_sweep_entry(const SweepEntry& entry);
//! The campaign metric of a sweep metric's name (std::invalid_argument when there is none).
[[nodiscard]] const CampaignMetric& sweep_metric(const Campaign& campaign, const std::string& name);

}  // namespace afsmc::io
