#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "afsmc/sim/channel_metrics.hpp"
#include "afsmc/sim/channel_spec.hpp"
#include "afsmc_io/acceptance.hpp"

namespace afsmc::io {

//! One controller's run in a comparison.
struct ComparisonEntry {
  std::string controller;         //!< e.g. "afsmc"
  std::filesystem::path run_dir;  //!< its own run folder (trajectory.csv, metrics.json, …)
  std::string status;             //!< "finished" | "diverged"
  std::vector<ChannelMetricsResult> metrics;  //!< per channel, in the order of `channels`
  Acceptance acceptance;
  std::vector<sim::ChannelSpec> channels;  //!< the run's channels (e.g. depth, heading)
};

//! comparison.csv: one row per controller, one column per metric of each channel, named
//! CHANNEL_METRIC_UNIT as metric_fields() reports them (angles in degrees).
[[nodiscard]] std::string comparison_csv(const std::vector<ComparisonEntry>& entries);

//! comparison.json: the same as an object per controller.
[[nodiscard]] std::string comparison_json(const std::string& scenario,
                                          const std::vector<ComparisonEntry>& entries);

//! comparison.md: controller × metric tables for depth and heading (angles in degrees).
[[nodiscard]] std::string comparison_markdown(const std::string& scenario,
                                              const std::vector<ComparisonEntry>& entries);

}  // namespace afsmc::io
