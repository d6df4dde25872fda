// Grid campaigns (`afsmc sweep`): the grid axes, the run ↔ (point, realization) mapping with
// common random numbers, and the per-point aggregation of grid.csv and envelope.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_runner.hpp"
#include "afsmc_io/campaign_seeds.hpp"
#include "afsmc_io/distribution.hpp"
#include "afsmc_io/sweep_outputs.hpp"

namespace {

using afsmc::io::Campaign;
using afsmc::io::CampaignError;
using afsmc::io::CampaignOptions;
using afsmc::io::DistributionError;
using afsmc::io::parse_grid_axis;

TEST(GridAxis, EvenlyFromAToBBothIncluded) {
  const auto axis = parse_grid_axis(" vehicle.fin_coefficient_factor = 0.25:4:16 ");
  EXPECT_EQ(axis.key, "vehicle.fin_coefficient_factor");
  const auto& v = axis.distribution.parameters;
  ASSERT_EQ(v.size(), 16U);
  EXPECT_EQ(v.front(), 0.25);
  EXPECT_EQ(v.back(), 4.0);
  EXPECT_DOUBLE_EQ(v[1], 0.5);
  EXPECT_EQ(parse_grid_axis("k=3:3:1").distribution.parameters, std::vector<double>{3.0});
  EXPECT_EQ(parse_grid_axis("k=-0.1:0.2:4").distribution.parameters[1], 0.0);  // not 2.8e-17
}

TEST(GridAxis, MalformedAxesAreRefusedNamingTheArgument) {
  for (const char* bad : {"k=1:2", "k=1:2:3:4", "=1:2:3", "k", "k=2:1:3", "k=1:2:0", "k=1:2:2.5",
                          "k=1:2:1001", "k=a:2:3", "k=1:nan:3"}) {
    try {
      (void)parse_grid_axis(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const DistributionError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

CampaignOptions grid_options(std::vector<std::string> grid, std::int64_t realizations) {
  CampaignOptions o;
  o.scenario_file = std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / "paper-disturbed.toml";
  o.grid = std::move(grid);
  o.realizations = realizations;
  o.sets = {"simulation.duration_s=4"};
  return o;
}

// Run i is realization i mod R of point ⌊i/R⌋ (the first axis slowest): the points' values, and
// the seed and --vary draws of realization r, the same in every point.
TEST(GridCampaign, RunsArePointsTimesRealizationsWithCommonRandomNumbers) {
  CampaignOptions o =
      grid_options({"vehicle.fin_coefficient_factor=1:2:2", "current.max_mps=0.6:0.9:3"}, 2);
  o.vary = {"current.direction_deg=uniform(90,150)"};
  const Campaign c(o);
  EXPECT_EQ(c.runs(), 2 * 3 * 2);
  EXPECT_EQ(c.grid_axes(), 2U);
  for (std::int64_t i = 0; i < c.runs(); ++i) {
    std::vector<double> drawn;
    const auto overrides = c.overrides(i, &drawn);
    const std::int64_t r = i % 2, point = i / 2;
    EXPECT_EQ(drawn[0], point / 3 == 0 ? 1.0 : 2.0) << i;
    EXPECT_DOUBLE_EQ(drawn[1], 0.6 + 0.15 * static_cast<double>(point % 3)) << i;
    std::vector<double> first;
    (void)c.overrides(r, &first);  // realization r of the first point
    EXPECT_EQ(drawn[2], first[2]) << i;
    EXPECT_EQ(overrides.back(),
              "simulation.seed=" + std::to_string(afsmc::io::run_seed(c.seed(), r)));
  }
}

TEST(GridCampaign, RefusesRunsWithAGridAndBadRealizations) {
  CampaignOptions o = grid_options({"vehicle.fin_coefficient_factor=1:2:2"}, 1);
  o.runs = 10;
  EXPECT_THROW(Campaign{o}, CampaignError);
  EXPECT_THROW(Campaign(grid_options({"vehicle.fin_coefficient_factor=1:2:2"}, 0)), CampaignError);
  EXPECT_THROW(Campaign(grid_options({"simulation.seed=1:2:2"}, 1)), CampaignError);
  CampaignOptions twice = grid_options({"vehicle.fin_coefficient_factor=1:2:2"}, 1);
  twice.vary = {"vehicle.fin_coefficient_factor=uniform(1,2)"};
  EXPECT_THROW(Campaign{twice}, CampaignError);
}

// Points whose draws are all rejected (k1 < 0 is not a gain) count as such, not as flown; the
// envelope lists where every realization passed.
TEST(GridCampaign, CellsAggregateTheirRealizations) {
  const Campaign c(grid_options({"depth.k1=-0.1:0.2:4"}, 3));
  const auto results = afsmc::io::run_campaign(c, {0, c.runs()}, {2});
  const auto cells = afsmc::io::sweep_cells(c, results);
  ASSERT_EQ(cells.size(), 4U);
  EXPECT_EQ(cells[0].point[0], -0.1);
  EXPECT_EQ(cells[0].bad_input, 3);  // k1 = −0.1
  EXPECT_EQ(cells[1].bad_input, 3);  // k1 = 0
  for (std::size_t p = 2; p < 4; ++p) {
    EXPECT_EQ(cells[p].runs, 3);
    EXPECT_EQ(cells[p].finished, 3);
    EXPECT_EQ(cells[p].passed, 0);  // 4 s: 10 m not reached
    EXPECT_GT(cells[p].means[0], 0.0);
  }
  const std::string csv = afsmc::io::sweep_grid_csv({{"afsmc", &c, &results}});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "controller,depth.k1,runs,passed,pass_rate,finished,diverged,bad_input,"
            "mean_depth_iae_m_s,mean_heading_iae_deg_s,mean_depth_actuator_variation_deg_per_s,"
            "mean_heading_actuator_variation_deg_per_s");
  EXPECT_NE(csv.find("\nafsmc,-0.1,3,0,0,0,0,3,nan,"), std::string::npos) << csv;
  const std::string md = afsmc::io::sweep_envelope_markdown("x", {{"afsmc", &c, &results}});
  EXPECT_NE(md.find("Passing points: 0 of 4."), std::string::npos) << md;
  EXPECT_NE(md.find("Passing envelope: `depth.k1` in none."), std::string::npos) << md;
}

}  // namespace

namespace {

// Two controllers on the same realizations: a controller against itself differs by exactly 0
// (p = 1); a different one is reported pooled and per point, with the same pairs.
TEST(GridCampaign, PairedDifferencesOnTheSameRealizations) {
  CampaignOptions a = grid_options({"vehicle.fin_coefficient_factor=1.5:2:2"}, 3);
  CampaignOptions b = a;
  b.sets.emplace_back("depth.k1=0.2");
  const Campaign ca(a), cb(b);
  const auto ra = afsmc::io::run_campaign(ca, {0, ca.runs()}, {2});
  const auto rb = afsmc::io::run_campaign(cb, {0, cb.runs()}, {1});
  const std::string self = afsmc::io::sweep_paired_csv({{"a", &ca, &ra}, {"a2", &ca, &ra}});
  EXPECT_NE(self.find("\npooled,a2,a,,depth_iae_m_s,6,0,0,"), std::string::npos) << self;
  EXPECT_NE(self.find(",0,0,0,1\n"), std::string::npos) << self;  // difference 0 [0, 0], p = 1
  const std::string csv = afsmc::io::sweep_paired_csv({{"a", &ca, &ra}, {"b", &cb, &rb}});
  // A header, 4 metrics pooled and 4 per each of the 2 points.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13) << csv;
  EXPECT_NE(csv.find("\npoint,b,a,1.5,depth_iae_m_s,3,"), std::string::npos) << csv;
  const std::string md = afsmc::io::sweep_paired_markdown("x", {{"a", &ca, &ra}, {"b", &cb, &rb}});
  EXPECT_NE(md.find("## b against a (6 pairs"), std::string::npos) << md;
  EXPECT_TRUE(afsmc::io::sweep_paired_csv({{"a", &ca, &ra}}).empty());  // one controller
}

}  // namespace
