// The campaign figures (afsmc_io/campaign_figures.hpp): what is drawn for every plant.
#include "afsmc_io/campaign_figures.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_runner.hpp"
#include "afsmc_io/campaign_summary.hpp"

namespace {

using afsmc::io::Campaign;
using afsmc::io::CampaignOptions;

CampaignOptions campaign_of(const char* scenario, std::int64_t runs, std::vector<std::string> vary,
                            const char* duration) {
  CampaignOptions o;
  o.scenario_file = std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / scenario;
  o.runs = runs;
  o.vary = std::move(vary);
  o.sets = {duration};
  return o;
}

// One scatter figure per --vary key: every flown run's drawn value and metrics, passed runs apart
// from the others; a rejected draw is not plotted.
TEST(CampaignFigures, OneScatterPerVaryKeyWithEveryFlownRun) {
  const Campaign c(campaign_of("paper-disturbed.toml", 12,
                               {"depth.k1=uniform(-0.1,0.3)", "current.max_mps=choice(0.6,0.9)"},
                               "simulation.duration_s=4"));
  const auto results = afsmc::io::run_campaign(c, {0, 12}, {2});
  const auto scripts = afsmc::io::campaign_figure_scripts(c, results);
  std::size_t scatters = 0;
  for (const auto& s : scripts) {
    if (!s.name.starts_with("scatter_")) continue;
    ++scatters;
    const auto fail = s.text.find("$fail << EOD\n"), end = s.text.find("EOD\n", fail + 12);
    ASSERT_NE(fail, std::string::npos) << s.text;
    std::size_t lines = 0;
    for (std::size_t p = s.text.find('\n', fail) + 1; p < end; p = s.text.find('\n', p) + 1)
      ++lines;
    const auto summary = afsmc::io::summarize_campaign(results);
    EXPECT_EQ(static_cast<std::int64_t>(lines), summary.finished + summary.diverged) << s.name;
    EXPECT_NE(s.text.find("set output 'scatter_"), std::string::npos);
  }
  EXPECT_EQ(scatters, 2U);
}

// Each benchmark plant's campaign draws the histograms of its channel, one scatter per --vary
// key and its envelope, named by its channel.
struct PlantFigures {
  const char* scenario;
  const char* vary;
  const char* duration;
  const char* figures;  // the figure names, in order
};

class CampaignFiguresOfPlants : public ::testing::TestWithParam<PlantFigures> {};

TEST_P(CampaignFiguresOfPlants, NameTheirChannel) {
  const PlantFigures& p = GetParam();
  const Campaign c(campaign_of(p.scenario, 6, {p.vary}, p.duration));
  const auto results = afsmc::io::run_campaign(c, {0, 6}, {1});
  std::string names;
  for (const auto& f : afsmc::io::campaign_figure_scripts(c, results))
    names += (names.empty() ? "" : " ") + f.name;
  EXPECT_EQ(names, p.figures);
}

INSTANTIATE_TEST_SUITE_P(
    Plants, CampaignFiguresOfPlants,
    ::testing::Values(PlantFigures{"ball-beam.toml", "ball_beam.ball_mass_kg=uniform(0.04,0.08)",
                                   "simulation.duration_s=5",
                                   "common histograms_position scatter_1 envelope_position"},
                      PlantFigures{"cart-pole.toml", "cart_pole.theta0_deg=uniform(-15,15)",
                                   "simulation.duration_s=5",
                                   "common histograms_cart scatter_1 envelope_cart"},
                      PlantFigures{"tora.toml", "tora.xi0_nd=uniform(0.5,1.5)",
                                   "simulation.duration_s=20",
                                   "common histograms_platform scatter_1 envelope_platform"}));

}  // namespace
