#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_runner.hpp"

namespace afsmc::io {

//! A tuning that cannot start (a bad --tune, --budget, --train or --test): nothing has run.
class TuneError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

//! One key searched by `afsmc tune` and its interval: "KEY=LO:HI" (searched linearly) or
//! "KEY=LO:HI:log" (searched in log LO … log HI; LO > 0).
struct TunedKey {
  std::string key;
  double lo = 0, hi = 0;
  bool log = false;

  //! Throws TuneError naming the argument: no '=', a bound that is not a finite number,
  //! LO ≥ HI, a log interval with LO ≤ 0, a third field other than "log".
  [[nodiscard]] static TunedKey parse(std::string_view argument);
  //! The value at u ∈ [0, 1] of the interval (u = 0: LO, u = 1: HI).
  [[nodiscard]] double at(double u) const noexcept;
  //! The inverse of at(), clamped to [0, 1].
  [[nodiscard]] double unit(double value) const noexcept;
};

//! The cost a tuning minimizes, the same for every controller (docs/tuning.md). Per run:
//!   J_run = Σ_c (IAE_c + w·TV_c)         in the channels' display units (m·s, °·s; TV in °/s)
//! plus `penalty` when the run finished and failed its acceptance; a run that diverged (or whose
//! values the scenario rejects) costs 10·penalty. A candidate's cost is the mean of J_run over
//! the runs of a set of conditions.
struct TuneCost {
  double variation_weight_s = 10.0;  //!< w [s]: the weight of the actuator's variation TV
  double penalty = 1000.0;           //!< added for a run that fails its acceptance

  //! J_run of one run of `campaign` (its record).
  [[nodiscard]] double of(const Campaign& campaign, const RunRecord& record) const;
};

//! What `afsmc tune` is asked to do.
struct TuneOptions {
  //! The conditions: the scenario, its --set arguments (the controller's among them), the --vary
  //! distributions of the model errors and the seed. Its `runs` is set by tune(): train + test.
  CampaignOptions conditions;
  std::vector<TunedKey> keys;  //!< at least one; each a number key of the scenario
  std::int64_t train = 10;     //!< training conditions: runs 0 … train − 1 of the conditions
  std::int64_t test = 20;      //!< held-out conditions: runs train … train + test − 1
  int budget = 100;            //!< evaluations of the optimizer (each over the training set)
  TuneCost cost;
};

//! One evaluated candidate: its values (one per key), and its cost and verdicts over a set of
//! conditions.
struct TuneCandidate {
  std::vector<double> values;
  double cost = std::numeric_limits<double>::quiet_NaN();
  std::int64_t runs = 0;    //!< runs flown
  std::int64_t passed = 0;  //!< of them, finished within their acceptance
};

//! What a tuning found.
struct TuneResult {
  std::string algorithm;  //!< e.g. "NLopt GN_DIRECT_L"
  //! The scenario's own values of the keys (with the --set arguments) on the training set: where
  //! the preset stands.
  TuneCandidate start;
  std::vector<TuneCandidate> history;  //!< every evaluation, in the optimizer's order
  std::size_t best = 0;                //!< the index in history of the lowest cost (the first)
  TuneCandidate best_test;             //!< history[best]'s values on the test set
  TuneCandidate start_test;            //!< start's values on the test set
  bool interrupted = false;            //!< stopped before the budget (RunControl::stop)
};

//! The assignments "KEY=VALUE" that set `keys` to `values` (shortest round-trip numbers).
[[nodiscard]] std::vector<std::string> tuned_assignments(const std::vector<TunedKey>& keys,
                                                         const std::vector<double>& values);

//! Minimizes the cost over the keys' box with a derivative-free global optimizer (NLopt's
//! DIRECT-L, deterministic: docs/decisions.md) within `budget` evaluations, each the mean cost
//! over the training runs (flown in parallel on control.threads; the same numbers for any thread
//! count); then flies the best and the starting values on the held-out test runs. `progress`
//! (may be empty) is called after each evaluation with the result so far. Validates everything
//! before any run: TuneError for the options, CampaignError or ScenarioError for the scenario,
//! and every key must be a number the scenario has (its start value lies inside its interval or
//! not: a start outside is flown as it is).
[[nodiscard]] TuneResult tune(TuneOptions options, const RunControl& control,
                              const std::function<void(const TuneResult&)>& progress = {});

//! tuned.toml: the best values as an overlay (tables and keys; `--set-file`), headed by comments
//! naming the command's scenario, algorithm, budget, costs and the test set's verdicts.
[[nodiscard]] std::string tuned_toml(const TuneOptions& options, const TuneResult& result);

//! history.csv: one row per evaluation: evaluation, each key's value, cost, runs, passed,
//! best_cost (the lowest so far).
[[nodiscard]] std::string tune_history_csv(const TuneOptions& options, const TuneResult& result);

//! summary.md: the keys, start and best values with their training and test costs and pass
//! counts, and how hard the law was to tune: the share of the evaluated candidates that pass
//! every training run, the spread (quartiles) of their cost, and the preset's cost above the
//! optimum's.
[[nodiscard]] std::string tune_summary_markdown(const std::string& name, const TuneOptions& options,
                                                const TuneResult& result);

}  // namespace afsmc::io
