#pragma once

#include <string>
#include <vector>

#include "afsmc_io/figures.hpp"
#include "afsmc_io/tune.hpp"

namespace afsmc::io {

//! The figure of a tuning, meant for OUT/figures/ beside OUT/history.csv: the cost of every
//! evaluation (those that pass every training run apart from those that do not), the lowest so
//! far, and the start's cost (`cost_history`).
[[nodiscard]] std::vector<FigureScript> tune_figure_scripts(const std::string& title,
                                                            const TuneOptions& options,
                                                            const TuneResult& result);

}  // namespace afsmc::io
