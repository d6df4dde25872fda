#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "afsmc_io/campaign.hpp"

namespace afsmc::app {

//! `afsmc campaign`'s arguments.
struct CampaignCommand {
  io::CampaignOptions options;  //!< scenario, --runs, --vary, --set, --seed (keep_runs_dir unset)
  int threads = 0;              //!< --threads ≥ 1; 0: the cores this process may use / its ranks
  std::filesystem::path out;    //!< --out; empty: out/campaign-<scenario name>
  bool keep_runs = false;       //!< --keep-runs: each run's outputs in OUT/runs/NNNN/
  bool figures = true;          //!< false with --no-figures
  bool force = false;           //!< --force: replace an --out that is not an afsmc folder
};

//! Runs the campaign on this process (and, under mpirun, on every rank: rank r flies
//! io::block_of(N, r, P)); rank 0 gathers the records and writes OUT/runs.csv, summary.json,
//! summary.md, envelope.csv and figures/. A progress bar with ETA on stderr (rank 0, once the
//! campaign has taken 1 s, at most 10 updates per second). SIGINT or SIGTERM (what mpirun sends
//! its ranks on Ctrl-C): the runs in flight finish, no new one starts, the completed ones are
//! written with "interrupted": true.
//! Returns the exit status: 0 done (failed runs are data, counted in the summary), 2 bad input
//! (nothing run, nothing written), 130 interrupted, 1 any other error.
[[nodiscard]] int run_campaign_command(const CampaignCommand& command);

//! `afsmc sweep`'s arguments: one grid campaign per controller (the same grid, realizations,
//! --set and seed; each with its channels' controller overrides).
struct SweepCommand {
  std::string scenario_name;                                             //!< heads the outputs
  std::vector<std::pair<std::string, io::CampaignOptions>> controllers;  //!< spec, its campaign
  int threads = 0;                                                       //!< as for campaign
  std::filesystem::path out;  //!< --out; empty: out/sweep-<scenario name>
  //! The heat maps' second quantity (io::sweep_metrics()); empty: the first channel's IAE.
  std::string metric;
  bool figures = true;
  bool force = false;  //!< --force, as for campaign
};

//! Flies every controller's grid campaign on this process (threads as for campaign, no MPI) and
//! writes OUT/grid.csv, OUT/envelope.md, OUT/figures/ and per controller OUT/CONTROLLER/ (the
//! campaign outputs). Every campaign is validated before the first run. Exit status as for
//! run_campaign_command.
[[nodiscard]] int run_sweep_command(const SweepCommand& command);

}  // namespace afsmc::app
