// io::plan_comparison, io::fly_comparison, io::comparison_entry: the one compare of the CLI and
// of Python.
#include "afsmc_io/compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using afsmc::io::ComparedRun;
using afsmc::io::Comparison;

const fs::path kDisturbed = fs::path(AFSMC_SOURCE_DIR) / "scenarios" / "paper-disturbed.toml";

afsmc::io::ScenarioReader reader(const fs::path& file) {
  return
      [file](const std::vector<std::string>& o) { return afsmc::io::read_scenario_file(file, o); };
}

const std::vector<std::string> kShort{"simulation.duration_s=3"};

TEST(Compare, PlansEverySpecBeforeAnyFliesWithTheOverridesThatFlyIt) {
  const Comparison c =
      afsmc::io::plan_comparison(reader(kDisturbed), kShort, {"afsmc", "smc/pid"}, "fallback");
  EXPECT_EQ(c.scenario_name, "paper-disturbed");
  EXPECT_EQ(c.channels, (std::vector<std::string>{"depth", "heading"}));
  ASSERT_EQ(c.runs.size(), 2U);
  EXPECT_EQ(c.runs[1].spec, "smc/pid");
  EXPECT_EQ(c.runs[1].overrides.front(), kShort.front()) << "the comparison's overrides first";
  const auto has = [&](const std::string& o) {
    const auto& v = c.runs[1].overrides;
    return std::find(v.begin(), v.end(), o) != v.end();
  };
  EXPECT_TRUE(has("depth.controller=smc"));
  EXPECT_TRUE(has("heading.controller=pid"));
  for (const ComparedRun& r : c.runs) {
    ASSERT_NE(r.run, nullptr);
    EXPECT_EQ(r.run->rows(), 0) << "planned, not flown";
  }
  // A bad spec fails in the plan, blamed on --controllers.
  try {
    (void)afsmc::io::plan_comparison(reader(kDisturbed), kShort, {"afsmc", "smc/bogus"}, "x");
    FAIL() << "planned a comparison with an unknown law";
  } catch (const afsmc::io::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("--controllers"), std::string::npos) << e.what();
  }
}

TEST(Compare, FliesInOrderAndStopsAtTheFirstRunThatMetAnotherDisturbance) {
  Comparison c =
      afsmc::io::plan_comparison(reader(kDisturbed), kShort, {"afsmc", "smc", "pid"}, "x");
  // The second run meets another realization of the current (another seed).
  std::vector<std::string> other = c.runs[1].overrides;
  other.push_back("simulation.seed=99");
  c.runs[1].run = afsmc::io::assemble(afsmc::io::read_scenario_file(kDisturbed, other));
  std::vector<std::string> flown;
  try {
    afsmc::io::fly_comparison(c, [&](ComparedRun& r) {
      flown.push_back(r.spec);
      r.run->run();
    });
    FAIL() << "a comparison over two realizations held";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("differs between 'afsmc' and 'smc'"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(flown, (std::vector<std::string>{"afsmc", "smc"})) << "pid is never flown";
  EXPECT_GT(c.runs[0].disturbance.rows, 0);
}

TEST(Compare, EveryRunOfOneScenarioMeetsTheSameDisturbanceAndHasItsEntry) {
  Comparison c = afsmc::io::plan_comparison(reader(kDisturbed), kShort, {"afsmc", "smc"}, "x");
  afsmc::io::fly_comparison(c, [](ComparedRun& r) { r.run->run(); });
  EXPECT_EQ(c.runs[0].disturbance.digest, c.runs[1].disturbance.digest);
  EXPECT_EQ(c.runs[0].disturbance.rows, c.runs[1].disturbance.rows);
  EXPECT_GT(c.runs[0].disturbance.rows, 0);
  const afsmc::io::ComparisonEntry e = afsmc::io::comparison_entry(c.runs[1], "out/smc");
  EXPECT_EQ(e.controller, "smc");
  EXPECT_EQ(e.run_dir, fs::path("out/smc"));
  EXPECT_EQ(e.status, "finished");
  ASSERT_EQ(e.channels.size(), 2U);
  EXPECT_EQ(e.channels[0].name, "depth");
  EXPECT_EQ(e.metrics.size(), 2U);
  EXPECT_EQ(e.acceptance.channels.size(), 2U);
}

}  // namespace
