#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "afsmc/sim/channel_metrics.hpp"
#include "afsmc/sim/channel_spec.hpp"
#include "afsmc_io/acceptance.hpp"
#include "afsmc_io/figures.hpp"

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

//! Overlay figures for DIR/figures/ (those of the plant's overlay hook when it has one, e.g.
//! depth, heading, stern planes, rudders; else per channel its output and its actuator): one
//! panel per controller, stacked on one time axis with the same y range, the reference in each, the
//! fin limits from `options` (its title is not used: `scenario` heads them), as gnuplot scripts
//! (common.gp reads each run's trajectory.csv once; paths relative to `figures_dir`).
[[nodiscard]] std::vector<FigureScript> overlay_scripts(const std::filesystem::path& figures_dir,
                                                        const std::string& scenario,
                                                        const std::vector<ComparisonEntry>& entries,
                                                        const FigureOptions& options = {});

}  // namespace afsmc::io
