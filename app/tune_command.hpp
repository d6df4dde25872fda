#pragma once

#include <filesystem>
#include <string>

#include "afsmc_io/tune.hpp"

namespace afsmc::app {

//! `afsmc tune`'s arguments.
struct TuneCommand {
  io::TuneOptions options;    //!< the conditions (the controller's --set among them), keys, budget
  std::string name;           //!< heads the outputs: "SCENARIO NAME, CONTROLLER"
  std::string folder_name;    //!< the default folder's name: "<scenario>-<controller>"
  int threads = 0;            //!< --threads ≥ 1; 0: the cores
  std::filesystem::path out;  //!< --out; empty: out/tune-<scenario>-<controller>
  bool figures = true;        //!< false with --no-figures
  bool force = false;         //!< --force, as for campaign
};

//! Tunes (io::tune) and writes OUT/tuned.toml, OUT/history.csv, OUT/summary.md and
//! OUT/figures/cost_history; progress on stderr once it has taken a second. SIGINT or SIGTERM:
//! the evaluation in flight finishes and what was evaluated is written, marked interrupted.
//! Returns the exit status: 0 done, 2 bad input (nothing run, nothing written), 130
//! interrupted, 1 any other error.
[[nodiscard]] int run_tune_command(const TuneCommand& command);

}  // namespace afsmc::app
