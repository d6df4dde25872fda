#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "afsmc/scenario.hpp"
#include "afsmc_io/campaign_record.hpp"
#include "afsmc_io/distribution.hpp"
#include "afsmc_io/envelope.hpp"

namespace afsmc::io {

//! The most runs one campaign takes: their results are kept in memory to the end, ≈ 130 bytes
//! per run of a two-channel plant (CampaignResults: 8 per metric and drawn value, 10 more), so at
//! most ≈ 1.3 GB.
inline constexpr std::int64_t kMaxCampaignRuns = 10000000;

//! The most --grid axes of a sweep (its tables and heat maps are two-dimensional).
inline constexpr std::size_t kMaxGridAxes = 2;

//! A campaign that cannot start (bad --runs, --vary, --set or scenario): nothing has run and
//! nothing has been written. what() names the argument.
class CampaignError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

//! What `afsmc campaign` is asked to do.
struct CampaignOptions {
  std::filesystem::path scenario_file;
  std::int64_t runs = 0;                //!< N ≥ 1
  std::vector<std::string> vary;        //!< "KEY=DISTRIBUTION" (see Distribution::parse)
  std::vector<std::string> sets;        //!< "KEY=VALUE", as `afsmc run --set`, for every run
  std::optional<std::uint64_t> seed;    //!< campaign seed S; default: the scenario's seed
  std::filesystem::path keep_runs_dir;  //!< non-empty: each run's outputs into DIR/NNNN/
  //! "KEY=a:b:n" (parse_grid_axis), at most kMaxGridAxes: the runs are the cells of the grid ×
  //! `realizations` (runs must then be 0), realization r of every cell flying the same seed and
  //! draws.
  std::vector<std::string> grid;
  std::int64_t realizations = 1;  //!< R ≥ 1 per grid cell
};

//! N runs of one scenario (a Monte Carlo campaign), validated up front. Run i flies the scenario
//! with the overrides: the --set arguments, then each --vary key at its draw from the stream
//! vary_seed(S, i, v), then simulation.seed = run_seed(S, i) (campaign_seeds.hpp). A run is a
//! pure function of (scenario text, options, i): the same record on any thread or process.
//! With a grid (a sweep), run i is realization r = i mod R of cell c = ⌊i/R⌋: the grid keys come
//! first (the first axis varies slowest), at the cell's point; the --vary keys and the seed are
//! those of run r of the campaign without a grid, the same in every cell (common random numbers).
class Campaign {
 public:
  //! Reads the scenario once and checks everything a run would otherwise trip over, before any
  //! run: N ≥ 1; every --vary argument parses, names no key twice, is not also --set, and is not
  //! simulation.seed; the scenario with the --set arguments loads; and each --vary key, set to one
  //! of its distribution's representatives (mean first) loads and assembles — a key that does not
  //! exist, or is not a number, fails all of them. Throws CampaignError or ScenarioError.
  explicit Campaign(CampaignOptions options);

  //! Flies run `index` (0 ≤ index < runs()): a draw the scenario rejects (e.g. a negative gain)
  //! gives a bad_input record with the message, a divergence a diverged one; thread-safe. With
  //! keep_runs_dir, writes the run's trajectory.csv, metrics.json and scenario.resolved.toml into
  //! keep_runs_dir/run_folder(index) (no figures). Throws only for output it cannot write.
  [[nodiscard]] RunRecord run(std::int64_t index) const;

  //! The override strings of run `index`, and its drawn values (one per --vary argument).
  [[nodiscard]] std::vector<std::string> overrides(std::int64_t index,
                                                   std::vector<double>* drawn = nullptr) const;

  [[nodiscard]] const CampaignOptions& options() const noexcept { return options_; }
  [[nodiscard]] std::int64_t runs() const noexcept { return options_.runs; }
  [[nodiscard]] std::uint64_t seed() const noexcept { return seed_; }
  //! The grid axes, then the --vary keys (the columns of drawn values, in this order).
  [[nodiscard]] const std::vector<VaryKey>& vary() const noexcept { return vary_; }
  //! How many of vary() are grid axes (the first ones).
  [[nodiscard]] std::size_t grid_axes() const noexcept { return grid_axes_; }
  //! The realization a run flies (its index without a grid).
  [[nodiscard]] std::int64_t realization(std::int64_t index) const noexcept {
    return grid_axes_ == 0 ? index : index % options_.realizations;
  }
  //! The scenario with the --set arguments only (its name heads the outputs).
  [[nodiscard]] const Scenario& base() const noexcept { return base_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  //! The metrics every run records (campaign_metrics() of the base scenario's run).
  [[nodiscard]] const std::vector<CampaignMetric>& metrics() const noexcept { return metrics_; }
  //! The channels of the plant (those of the base scenario's run), and the words of its columns
  //! (sim::Run::column_info; empty for a plant whose figure hooks name their own).
  [[nodiscard]] const std::vector<sim::ChannelSpec>& channels() const noexcept { return channels_; }
  [[nodiscard]] const std::vector<sim::ColumnInfo>& columns() const noexcept { return columns_; }
  //! Where every finished run's channel outputs (depth and heading) are sampled (the base
  //! scenario's log grid).
  [[nodiscard]] const EnvelopeGrid& grid() const noexcept { return grid_; }
  //! "0042": the index zero-padded to the width of runs() − 1, at least 4 digits.
  [[nodiscard]] std::string run_folder(std::int64_t index) const;

 private:
  CampaignOptions options_;
  std::string text_;  // the scenario file, read once
  std::vector<VaryKey> vary_;
  std::size_t grid_axes_ = 0;
  Scenario base_;
  std::string name_;
  std::uint64_t seed_ = 0;
  EnvelopeGrid grid_;
  std::vector<CampaignMetric> metrics_;
  std::vector<sim::ChannelSpec> channels_;
  std::vector<sim::ColumnInfo> columns_;
};

}  // namespace afsmc::io
