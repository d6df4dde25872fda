#pragma once

#include <filesystem>
#include <string>

#include "afsmc/scenario.hpp"
#include "afsmc/sim/run.hpp"
#include "afsmc/sim/trajectory.hpp"

namespace afsmc::io {

//! trajectory.csv: a header row of column names, then one row per logged sample; numbers in
//! shortest round-trip form (so equal runs give equal bytes), "nan" where a value does not exist.
[[nodiscard]] std::string trajectory_csv(const Trajectory& trajectory);

//! metrics.json: the run's status; per channel its law (controller, parameters, final adapted
//! values, outer loop), its unit and metrics.
[[nodiscard]] std::string metrics_json(const sim::Run& run, const Scenario& scenario);

//! Writes trajectory.csv, metrics.json and scenario.resolved.toml into `dir` (created if
//! needed), each complete or not at all. Throws std::runtime_error naming a file it cannot write.
void write_run_outputs(const std::filesystem::path& dir, const sim::Run& run,
                       const Scenario& scenario);

}  // namespace afsmc::io
