// Equal-care tuning (afsmc tune): the search interval's syntax, the stated cost, validation before
// any run, the budget, determinism over thread counts, and the overlay it writes read back.
#include "afsmc_io/tune.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "afsmc_io/scenario_file.hpp"

namespace {

using afsmc::io::TunedKey;
using afsmc::io::TuneError;
using afsmc::io::TuneOptions;
using afsmc::io::TuneResult;

const std::filesystem::path kBallBeam =
    std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / "ball-beam.toml";

// The SMC of the ball and beam, its switching gain δ searched in log scale: 3 training and 2 test
// runs of a model error drawn per run.
TuneOptions smc_on_the_ball(int budget) {
  TuneOptions o;
  o.conditions.scenario_file = kBallBeam;
  o.conditions.sets = {"position.controller=smc"};
  o.conditions.vary = {"ball_beam.true_mass_factor=uniform(0.8,1.5)"};
  o.conditions.seed = 7;
  o.keys = {TunedKey::parse("position.smc.delta=0.5:20:log")};
  o.train = 3;
  o.test = 2;
  o.budget = budget;
  return o;
}

TEST(TunedKey, ParsesLinearAndLogIntervalsAndMapsTheUnitInterval) {
  const TunedKey lin = TunedKey::parse("depth.smc.delta=0.2:1.2");
  EXPECT_EQ(lin.key, "depth.smc.delta");
  EXPECT_FALSE(lin.log);
  EXPECT_DOUBLE_EQ(lin.at(0.0), 0.2);
  EXPECT_DOUBLE_EQ(lin.at(0.5), 0.7);
  EXPECT_DOUBLE_EQ(lin.unit(0.7), 0.5);
  const TunedKey log = TunedKey::parse("x=0.1:10:log");
  EXPECT_TRUE(log.log);
  EXPECT_NEAR(log.at(0.5), 1.0, 1e-12);  // the geometric middle
  EXPECT_NEAR(log.unit(1.0), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(log.unit(1e6), 1.0);  // clamped
}

TEST(TunedKey, RefusesWhatIsNotAnInterval) {
  for (const char* bad : {"x", "=1:2", "x=1", "x=2:1", "x=1:1", "x=a:2", "x=1:nan", "x=1:2:lin",
                          "x=0:1:log", "x=1:2:log:3", "x=1e999:2"}) {
    EXPECT_THROW((void)TunedKey::parse(bad), TuneError) << bad;
  }
  try {
    (void)TunedKey::parse("depth.smc.delta=2:1");
  } catch (const TuneError& e) {
    EXPECT_NE(std::string(e.what()).find("--tune depth.smc.delta=2:1: LO must be < HI"),
              std::string::npos)
        << e.what();
  }
}

TEST(Tune, ValidatesBeforeAnyRun) {
  TuneOptions o = smc_on_the_ball(4);
  o.keys = {TunedKey::parse("position.smc.dleta=0.5:20")};
  EXPECT_THROW((void)afsmc::io::tune(o, {1, nullptr, nullptr}), TuneError);  // not a key
  o = smc_on_the_ball(0);
  EXPECT_THROW((void)afsmc::io::tune(o, {1, nullptr, nullptr}), TuneError);  // budget 0
  o = smc_on_the_ball(4);
  o.conditions.sets.push_back("position.smc.delta=2");
  EXPECT_THROW((void)afsmc::io::tune(o, {1, nullptr, nullptr}), TuneError);  // also --set
  o = smc_on_the_ball(4);
  o.keys.push_back(o.keys.front());
  EXPECT_THROW((void)afsmc::io::tune(o, {1, nullptr, nullptr}), TuneError);  // twice
}

TEST(Tune, SpendsTheBudgetKeepsTheBestAndIsTheSameOnAnyThreadCount) {
  const TuneOptions o = smc_on_the_ball(9);
  const TuneResult one = afsmc::io::tune(o, {1, nullptr, nullptr});
  const TuneResult two = afsmc::io::tune(o, {2, nullptr, nullptr});
  ASSERT_EQ(one.history.size(), 9U);
  ASSERT_EQ(two.history.size(), 9U);
  for (std::size_t e = 0; e < one.history.size(); ++e) {
    EXPECT_EQ(one.history[e].values, two.history[e].values) << e;
    EXPECT_EQ(one.history[e].cost, two.history[e].cost) << e;  // bit for bit
    EXPECT_EQ(one.history[e].runs, 3);
    EXPECT_GE(one.history[e].values.front(), 0.5);
    EXPECT_LE(one.history[e].values.front(), 20.0);
  }
  const auto lowest =
      std::min_element(one.history.begin(), one.history.end(),
                       [](const auto& a, const auto& b) { return a.cost < b.cost; });
  EXPECT_EQ(one.history[one.best].cost, lowest->cost);
  EXPECT_EQ(one.best_test.runs, 2);
  EXPECT_EQ(one.start_test.runs, 2);
  EXPECT_EQ(one.start.values, std::vector<double>{0.5});  // ball-beam.toml's [position.smc] δ
  EXPECT_EQ(one.best_test.cost, two.best_test.cost);
  EXPECT_FALSE(one.interrupted);
}

TEST(Tune, AFailedAcceptanceCostsThePenalty) {
  // δ so small that the SMC cannot hold the ball against the heavier ball: the runs fail their
  // acceptance and cost more than the penalty; the tuned δ passes them.
  TuneOptions o = smc_on_the_ball(9);
  o.keys = {TunedKey::parse("position.smc.delta=0.001:0.002")};
  const TuneResult weak = afsmc::io::tune(o, {2, nullptr, nullptr});
  for (const auto& c : weak.history) {
    EXPECT_LT(c.passed, c.runs);
    EXPECT_GT(c.cost, o.cost.penalty * static_cast<double>(c.runs - c.passed) /
                          static_cast<double>(c.runs));
  }
}

TEST(Tune, TheOverlayReadsBackAsTheTunedValues) {
  const TuneOptions o = smc_on_the_ball(5);
  const TuneResult r = afsmc::io::tune(o, {2, nullptr, nullptr});
  const std::filesystem::path file =
      std::filesystem::path(testing::TempDir()) / "afsmc-tuned-overlay.toml";
  std::ofstream(file) << afsmc::io::tuned_toml(o, r);
  const std::vector<std::string> set = afsmc::io::overlay_assignments(file);
  ASSERT_EQ(set.size(), 1U);
  EXPECT_EQ(set.front().substr(0, set.front().find('=') + 1), "position.smc.delta=");
  const afsmc::Scenario s = afsmc::io::load_scenario(kBallBeam, set);
  EXPECT_EQ(afsmc::io::number_at(s, "position.smc.delta"), r.history[r.best].values.front());
  std::filesystem::remove(file);
  // The history has a row per evaluation after its header.
  const std::string csv = afsmc::io::tune_history_csv(o, r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "evaluation,position.smc.delta,cost,runs,passed,best_cost");
}

}  // namespace
