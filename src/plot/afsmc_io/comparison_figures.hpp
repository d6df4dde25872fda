#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "afsmc_io/comparison.hpp"
#include "afsmc_io/figures.hpp"

namespace afsmc::io {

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
