// The REMUS autopilot through its servo model (docs/control.md, "Through the servo"): on
// servo-lag.toml (fins lagging with T = 1 s) both robust laws limit-cycle in heading and fail;
// told the servo (servo_model.time_constant_s = 1) both hold, the fins moving no more than on
// instantaneous fins' order. The laws' outputs δ* and their filtered value are logged.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "afsmc_io/scenario_file.hpp"

namespace {

std::unique_ptr<afsmc::sim::Run> fly(std::vector<std::string> sets,
                                     const char* scenario = "servo-lag.toml") {
  auto run = afsmc::io::prepare_run(
      std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / scenario, sets);
  (void)run->record();
  run->run();
  return run;
}

TEST(ServoModel, CarriesBothRobustLawsThroughASlowServo) {
  for (const char* law : {"afsmc", "smc"}) {
    const std::vector<std::string> l{std::string("depth.controller=") + law,
                                     std::string("heading.controller=") + law};
    auto blind = l, aware = l;
    aware.emplace_back("servo_model.time_constant_s=1");
    const auto without = fly(blind), with = fly(aware);
    ASSERT_EQ(with->status().code, afsmc::sim::RunStatus::Code::finished) << law;
    EXPECT_FALSE(without->acceptance().passed()) << law;
    EXPECT_TRUE(with->acceptance().passed()) << law;
    // The heading error over the hold: the limit cycle of ±3–4° gone, within 0.5°.
    EXPECT_LT(with->metrics(1).iae, 0.5 * without->metrics(1).iae) << law;
    const auto columns = with->columns();
    for (const char* c : {"delta_s_star", "delta_r_star", "delta_s_filtered", "delta_r_filtered"})
      EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;
  }
}

// flight-ready.toml (docs/results.md, "A flight-ready loop"): 20 Hz, one period of delay, fins
// lagging 1 s behind a rate limit, noise through the Kalman filters. Over three realizations both
// tuned laws hold, the AFSMC's fins moving less than the SMC's; without the servo model the
// AFSMC's heading limit-cycles.
TEST(ServoModel, OnTheFlightReadyLoopBothLawsHoldOnlyThroughIt) {
#ifdef AFSMC_SANITIZED_BUILD
  // Seven whole flights test numbers, not memory safety (the stored summary of flight-ready.toml
  // and the no-allocation case fly the same code under the sanitizers): Release builds only.
  GTEST_SKIP() << "seven flights: Release builds only";
#endif
  for (const char* seed : {"simulation.seed=1", "simulation.seed=2", "simulation.seed=3"}) {
    const auto afsmc = fly({seed}, "flight-ready.toml");
    const auto smc =
        fly({seed, "depth.controller=smc", "heading.controller=smc"}, "flight-ready.toml");
    EXPECT_TRUE(afsmc->acceptance().passed()) << seed;
    EXPECT_TRUE(smc->acceptance().passed()) << seed;
    for (std::size_t c = 0; c < 2; ++c)
      EXPECT_LT(afsmc->metrics(c).total_variation_rate, smc->metrics(c).total_variation_rate)
          << seed << " channel " << c;
  }
  EXPECT_FALSE(fly({"servo_model.time_constant_s=0"}, "flight-ready.toml")->acceptance().passed());
}

TEST(ServoModel, OffLogsNothingMoreAndBadKeysAreNamed) {
  const auto run = afsmc::io::prepare_run(
      std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / "servo-lag.toml", {});
  const auto columns = run->columns();
  EXPECT_EQ(std::find(columns.begin(), columns.end(), std::string("delta_r_star")), columns.end());
  for (const auto& [set, key] :
       {std::pair{"servo_model.time_constant_s=-1", "servo_model.time_constant_s"},
        std::pair{"servo_model.filter_frequency_rad_s=0", "servo_model.filter_frequency_rad_s"},
        std::pair{"servo_model.tracking_gain_per_s=0", "servo_model.tracking_gain_per_s"}}) {
    try {
      (void)afsmc::io::prepare_run(
          std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / "servo-lag.toml",
          {"servo_model.time_constant_s=1", set});
      ADD_FAILURE() << set << " accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
