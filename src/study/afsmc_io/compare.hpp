#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "afsmc/sim/run.hpp"
#include "afsmc_io/column_digest.hpp"
#include "afsmc_io/comparison.hpp"
#include "afsmc_io/comparison_plan.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace afsmc::io {

//! One controller of a comparison: its spec, the overrides that fly it, its scenario read with
//! them and its run, and (once flown) the disturbance it met.
struct ComparedRun {
  std::string spec;                    //!< e.g. "smc/pid"
  std::vector<std::string> overrides;  //!< the comparison's, then the spec's (controller_overrides)
  ReadScenario scenario;               //!< read with `overrides`
  std::unique_ptr<sim::Run> run;       //!< assembled; flown by fly_comparison
  //! The digest of the plant's disturbance columns, attached to `run` by fly_comparison.
  std::unique_ptr<ColumnDigest> digest;
  DisturbanceRecord disturbance;  //!< what it met, once flown
};

//! `afsmc compare` (and afsmc.compare in Python): one scenario flown once per controller spec,
//! on the same plant, references and disturbance realization.
struct Comparison {
  std::string scenario_name;          //!< the scenario's name, else the fallback name
  std::vector<std::string> channels;  //!< the channels of its run, in order
  std::vector<ComparedRun> runs;      //!< one per spec, in their order
};

//! Assembles a scenario's run (io::assemble, or one that assembles it differently).
using RunAssembler = std::function<std::unique_ptr<sim::Run>(const ReadScenario&)>;

//! Reads the scenario (read(overrides)) and assembles its run with `inspect` (never flown: its
//! channels), then every spec's scenario and run (io::assemble; none flown):
//! a bad spec or key fails here (ScenarioError, controller_overrides), before anything is flown
//! or written. `specs` as controller_specs gives them; `fallback_name` names a scenario without
//! a name (e.g. its file's stem).
[[nodiscard]] Comparison plan_comparison(const ScenarioReader& read,
                                         const std::vector<std::string>& overrides,
                                         const std::vector<std::string>& specs,
                                         const std::string& fallback_name,
                                         const RunAssembler& inspect = assemble);

//! Flies every run in order: attaches its disturbance digest, calls fly(run), which attaches
//! what writes or records it and flies run.run (sim::Run::run), then records the disturbance it
//! met and checks that every run so far met the same one (check_same_disturbance: throws
//! std::runtime_error, and the runs after it are not flown).
void fly_comparison(Comparison& comparison, const std::function<void(ComparedRun&)>& fly);

//! The entry of a flown run in the comparison's tables and overlays, its folder `run_dir`.
[[nodiscard]] ComparisonEntry comparison_entry(const ComparedRun& run,
                                               const std::filesystem::path& run_dir);

}  // namespace afsmc::io
