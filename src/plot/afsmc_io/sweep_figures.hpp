#pragma once

#include <string>
#include <vector>

#include "afsmc_io/figures.hpp"
#include "afsmc_io/sweep_outputs.hpp"

namespace afsmc::io {

//! The figures of a sweep, meant for OUT/figures/: per controller heat maps of the pass rate and
//! of the mean of `metric` (a sweep_metrics() name) over a 2-axis grid (heatmap_CONTROLLER), or
//! for a 1-axis grid one figure of the pass rate and the metric of every controller against the
//! axis (pass_rate).
[[nodiscard]] std::vector<FigureScript> sweep_figure_scripts(const std::string& scenario,
                                                             const std::vector<SweepEntry>& entries,
                                                             const std::string& metric);

}  // namespace afsmc::io
