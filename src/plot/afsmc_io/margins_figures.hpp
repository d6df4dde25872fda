#pragma once

#include <vector>

#include "afsmc_io/figures.hpp"
#include "afsmc_io/margins.hpp"

namespace afsmc::io {

//! The figures of `afsmc margins`, meant for OUT/figures/ beside OUT/loop_response.csv: per
//! channel (`loop_<channel>`), the Bode plot of the loop broken at its command: |L(jω)| in dB
//! with the 0 dB line and the gain crossover marked, ∠L(jω) with the −180° lines and the phase
//! crossovers marked, the margins in the title.
[[nodiscard]] std::vector<FigureScript> margins_figure_scripts(const MarginsResult& result);

}  // namespace afsmc::io
