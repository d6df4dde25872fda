#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_record.hpp"
#include "afsmc_io/campaign_results.hpp"
#include "afsmc_io/campaign_summary.hpp"

namespace afsmc::io {

//! How a campaign was executed: reported in summary.json and summary.md, never in runs.csv.
struct CampaignExecution {
  int threads = 1;           //!< worker threads per process
  int processes = 1;         //!< MPI ranks (1 without MPI)
  double wall_time_s = 0;    //!< flying the runs and gathering their records [s]
  bool interrupted = false;  //!< stopped by SIGINT: only the completed runs are written
};

//! runs.csv: a header row, then one row per completed run (records not run are left out), in
//! index order: index, seed, one column per --vary key (named by the key, its dots made
//! underscores: vehicle_fin_coefficient_factor), status (finished |
//! diverged | bad_input), failure_reason (quoted when it needs it), acceptance_passed (0/1), and
//! the columns of campaign.metrics(). Numbers in shortest round-trip form, "nan" where a value
//! does not exist: the same records give the same bytes.
[[nodiscard]] std::string runs_csv(const Campaign& campaign, const CampaignResults& results);

//! summary.json: the campaign's parameters (scenario, runs, seed and its derivation, --vary,
//! --set), execution, outcome counts, per-metric statistics (count, missing, mean, std, min,
//! p5, p50, p95, max, worst and its run), per --vary key the statistics of the draws, and every
//! failed run (index, seed, status, reason).
[[nodiscard]] std::string summary_json(const Campaign& campaign, const CampaignResults& results,
                                       const CampaignSummary& summary,
                                       const CampaignExecution& execution);

//! summary.md: the same for a reader (tables; at most 50 failed runs listed).
[[nodiscard]] std::string summary_markdown(const Campaign& campaign, const CampaignResults& results,
                                           const CampaignSummary& summary,
                                           const CampaignExecution& execution);

//! The stem of a channel's columns in envelope.csv: its output column with the unit it is
//! written in, "z_m", "psi_deg" (angles in degrees), "x_m".
[[nodiscard]] std::string envelope_column(const sim::ChannelSpec& channel);

//! envelope.csv: per instant of campaign.grid(): t, then for each channel's output (e.g. z
//! [m] and psi, written in degrees) the min, p5, p50, p95 and max over the finished runs
//! (envelope_column() + "_min", z_m_p5, …, psi_deg_max), runs (how many runs have a value there:
//! min and max are over them) and quantile_runs (those the quantiles are over: the finished runs
//! of index < EnvelopeAccumulator::kQuantileRuns). Empty string when no run finished.
[[nodiscard]] std::string envelope_csv(const Campaign& campaign, const CampaignResults& results);

//! Writes runs.csv, summary.json, summary.md and envelope.csv into `dir` (created if needed;
//! each file complete or not at all); its figures are write_campaign_figures'
//! (afsmc_io/campaign_figures.hpp).
void write_campaign_outputs(const std::filesystem::path& dir, const Campaign& campaign,
                            const CampaignResults& results, const CampaignExecution& execution);

}  // namespace afsmc::io
