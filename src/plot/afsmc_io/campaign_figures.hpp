#pragma once

#include <filesystem>
#include <vector>

#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_results.hpp"
#include "afsmc_io/figures.hpp"

namespace afsmc::io {

//! The campaign's figures, for DIR/figures/ (each drawn by the one gnuplot process of the
//! folder): common.gp (the look), histograms_depth and histograms_heading (one panel per metric
//! that some finished run has, over the finished runs: ⌈√n⌉ bins (5 to 40) over the values'
//! range, one bar for constant values, said so; angles in degrees, rates in °/s, fractions in
//! %; the metrics without any value named below), and, when a run finished, envelope_depth and
//! envelope_heading (min–max and p5–p95 bands and the median vs time, from ../envelope.csv, and
//! the base scenario's reference when no --vary key changes it).
[[nodiscard]] std::vector<FigureScript> campaign_figure_scripts(const Campaign& campaign,
                                                                const CampaignResults& results);

//! Renders campaign_figure_scripts into dir/figures (gnuplot; dir holds the campaign's outputs,
//! write_campaign_outputs). Returns the figure report.
FigureReport write_campaign_figures(const std::filesystem::path& dir, const Campaign& campaign,
                                    const CampaignResults& results);

}  // namespace afsmc::io
