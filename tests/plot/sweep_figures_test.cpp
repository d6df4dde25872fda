// The sweep's figures as a reviewer reads them: axes in words with units and a tic at every grid
// value, colour-blind-safe maps, the metric where every run passed (grey elsewhere, so failed
// points do not set its scale), and a difference map against the first controller.
#include "afsmc_io/sweep_figures.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_runner.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace {

using afsmc::io::Campaign;
using afsmc::io::CampaignOptions;
using afsmc::io::FigureScript;

bool contains(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

const std::string& text_of(const std::vector<FigureScript>& scripts, const std::string& name) {
  for (const FigureScript& s : scripts)
    if (s.name == name) return s.text;
  static const std::string kNone;
  ADD_FAILURE() << "no figure " << name;
  return kNone;
}

TEST(KeyWords, AKeyInWordsWithoutTheUnitItsNameSpells) {
  const afsmc::PlantId remus{};
  EXPECT_EQ(afsmc::io::key_words(remus, "current.mean_mps").words, "current mean");
  EXPECT_EQ(afsmc::io::key_words(remus, "current.mean_mps").unit, "m/s");
  EXPECT_EQ(afsmc::io::key_words(remus, "vehicle.fin_coefficient_factor").words,
            "vehicle fin coefficient factor");
  EXPECT_EQ(afsmc::io::key_words(remus, "vehicle.fin_coefficient_factor").unit, "1");
  EXPECT_EQ(afsmc::io::key_words(remus, "vehicle.fin_time_constant_s").words,
            "vehicle fin time constant");
  EXPECT_EQ(afsmc::io::key_words(remus, "heading.lambda").unit, "1/s");
  // Not a key: its words, no unit; a table's word is never dropped.
  EXPECT_EQ(afsmc::io::key_words(remus, "no_such.key_s").words, "no such key");
  EXPECT_EQ(afsmc::io::key_words(remus, "no_such.key_s").unit, "");
  EXPECT_EQ(afsmc::io::key_words(remus, "m.s").words, "m s");
}

TEST(SweepFigures, HeatMapsInWordsColourBlindSafeWithTheirDifference) {
  CampaignOptions o;
  o.scenario_file = std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / "robust-disturbed.toml";
  o.grid = {"vehicle.fin_coefficient_factor=0.5:2:3", "current.mean_mps=0:0.4:3"};
  o.realizations = 1;
  CampaignOptions b = o;
  b.sets = {"depth.controller=smc", "heading.controller=smc"};
  const Campaign ca(o), cb(b);
  const auto ra = afsmc::io::run_campaign(ca, {0, ca.runs()}, {2});
  const auto rb = afsmc::io::run_campaign(cb, {0, cb.runs()}, {2});
  const auto scripts = afsmc::io::sweep_figure_scripts(
      "robust", {{"afsmc", &ca, &ra}, {"smc", &cb, &rb}}, "depth_iae_m_s");
  for (const char* name : {"heatmap_afsmc", "heatmap_smc", "difference_smc_vs_afsmc"}) {
    SCOPED_TRACE(name);
    const std::string& s = text_of(scripts, name);
    EXPECT_TRUE(contains(s, "set xlabel 'vehicle fin coefficient factor'"));
    EXPECT_TRUE(contains(s, "set ylabel 'current mean [m/s]'"));
    EXPECT_TRUE(contains(s, "set xtics (0.5, 1.25, 2)"));
    EXPECT_TRUE(contains(s, "set ytics (0, 0.2, 0.4)"));
    EXPECT_FALSE(contains(s, "#1a9850")) << "no red–green scale";
    EXPECT_TRUE(contains(s, "with boxxyerror fs solid 1.0 noborder fc rgb '#bdbdbd'"));
  }
  // fins × 0.5 cannot hold the depth (docs/results.md): its cells are grey, not the top of the
  // scale; the scale is that of the points where every run passed.
  const std::string& map = text_of(scripts, "heatmap_afsmc");
  EXPECT_TRUE(contains(map, "where every run passed (grey: not every run passed)"));
  const std::size_t at = map.find("set cbrange [", map.find("where every run passed"));
  ASSERT_NE(at, std::string::npos);
  const double top = std::stod(map.substr(map.find(':', at) + 1));
  EXPECT_LT(top, 400.0) << "a failed point's IAE (≈ 2400 m·s) would set it";
  const std::string& difference = text_of(scripts, "difference_smc_vs_afsmc");
  EXPECT_TRUE(contains(difference, "(-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')"));
  EXPECT_TRUE(contains(difference, "smc − afsmc"));
  const std::size_t range = difference.find("set cbrange [");
  ASSERT_NE(range, std::string::npos);
  const double lo = std::stod(difference.substr(range + 13));
  const double hi = std::stod(difference.substr(difference.find(':', range) + 1));
  EXPECT_DOUBLE_EQ(lo, -hi) << "a difference scale centred on 0";
  // One controller: no difference map.
  const auto one =
      afsmc::io::sweep_figure_scripts("robust", {{"afsmc", &ca, &ra}}, "depth_iae_m_s");
  for (const FigureScript& s : one)
    EXPECT_FALSE(contains(s.name, "difference")) << s.name;
}

}  // namespace
