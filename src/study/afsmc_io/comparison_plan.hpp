#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "afsmc_io/scenario_file.hpp"

namespace afsmc::io {

//! The controller specs of a comparison, as `--controllers "afsmc,smc,smc/pid"` names them:
//! at least one, none empty, none twice (each names a folder of the outputs). Throws
//! ScenarioError at "--controllers". `shown` is how the message quotes the list.
[[nodiscard]] std::vector<std::string> controller_specs(const std::vector<std::string>& specs,
                                                        const std::string& shown);
//! The same for a comma-separated list.
[[nodiscard]] std::vector<std::string> controller_specs(const std::string& list);

//! Reads the compared scenario with more overrides (the file or text of the comparison).
using ScenarioReader = std::function<ReadScenario(const std::vector<std::string>& overrides)>;

//! The overrides that fly `spec` on `channels` ("pid": every channel with pid;
//! "smc/integral_smc": the first channel smc, the second integral_smc), checked by reading the
//! scenario with `sets` and them: a law that is empty or unknown is blamed on --controllers,
//! not on an override the user never typed. Throws ScenarioError.
[[nodiscard]] std::vector<std::string> controller_overrides(
    const ScenarioReader& read, const std::vector<std::string>& sets, const std::string& spec,
    const std::vector<std::string>& channels);

//! What a comparison knows of the disturbance a controller's run met: its logged rows and the
//! digest of the plant's disturbance columns (ColumnDigest).
struct DisturbanceRecord {
  std::string spec;
  std::int64_t rows = 0;
  std::uint64_t digest = 0;
};

//! A comparison holds only when every run met the same disturbance: throws std::runtime_error
//! ("the disturbance differs between 'afsmc' and 'smc': the comparison is void") when two runs of
//! the same length (one that ended early met a shorter one) have different digests.
void check_same_disturbance(std::span<const DisturbanceRecord> runs);

}  // namespace afsmc::io
