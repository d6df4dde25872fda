// The step loop of a fully assembled simulation allocates nothing: the shipped scenarios and the
// other controllers, loaded and assembled first, then global operator new counted over every
// SampledLoop::step() (plant RK4, both controllers, fins, current, sensor noise, metrics,
// logging) to the end of the run. Its own executable, with allocation_counter.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/sim/loop_break.hpp"
#include "afsmc_io/column_digest.hpp"
#include "afsmc_io/csv_writer.hpp"
#include "afsmc_io/envelope.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "allocation_counter.hpp"

namespace {

struct Case {
  const char* name;  //!< the test's name
  const char* scenario;
  std::vector<std::string> sets;
  std::vector<std::string> envelope = {"z", "psi"};  //!< the columns a campaign's envelope takes
  bool broken = false;  //!< the loop broken at its first channel's command (afsmc margins)
};

std::string describe(const Case& c) {
  std::string s = c.scenario;
  for (const auto& o : c.sets)
    s += " --set " + o;
  return s;
}

// gtest prints the parameter with the test's name.
void PrintTo(const Case& c, std::ostream* os) {
  *os << describe(c);
}

class StepLoop : public ::testing::TestWithParam<Case> {};

TEST_P(StepLoop, AllocatesNothingFromTheFirstStepToTheEnd) {
  const Case& c = GetParam();
  std::vector<std::string> sets = c.sets;
  sets.emplace_back("simulation.duration_s=30");
  const auto file = std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / c.scenario;
  const auto sim = afsmc::io::prepare_run(file, sets);
  if (c.broken) {
    afsmc::sim::LoopBreak b;
    for (std::int64_t k = 0; k <= sim->control_steps(); ++k)
      b.injected.push_back(0.001 * std::sin(0.1 * static_cast<double>(k)));
    sim->break_loop(std::move(b));
  }
  // Every sink a command attaches streams without allocating: the trajectory.csv writer, the
  // campaign's envelope sampler, the comparison's digest; and the in-memory record.
  // One file per case and process: CTest runs the cases in parallel.
  const std::filesystem::path csv =
      std::filesystem::path(::testing::TempDir()) /
      (std::string("no_alloc_") + c.name + "_" + std::to_string(::getpid()) + ".csv");
  afsmc::io::CsvWriter writer(csv);
  sim->attach(writer);
  const auto grid = afsmc::io::EnvelopeGrid::of_run(30.0, 0.05);
  afsmc::io::GridSampler envelope(grid, c.envelope);
  sim->attach(envelope);
  const auto disturbance = sim->disturbance_columns();
  afsmc::io::ColumnDigest digest({disturbance.begin(), disturbance.end()});
  sim->attach(digest);
  (void)sim->record();
  long steps = 0;
  const long before = allocation_count();
  while (sim->step())
    ++steps;
  const long allocations = allocation_count() - before;
  EXPECT_EQ(allocations, 0) << describe(c);
  EXPECT_EQ(sim->status().code, afsmc::sim::RunStatus::Code::finished) << describe(c);
  EXPECT_EQ(steps, sim->control_steps()) << describe(c);
  EXPECT_GT(sim->trajectory().rows(), 500U);  // it did log
  EXPECT_EQ(digest.rows(), sim->rows());
  writer.finish();
  EXPECT_GT(std::filesystem::file_size(csv), 100000U);
  std::filesystem::remove(csv);
}

std::vector<double> g_escape;  // a global: the compiler cannot elide its allocations

TEST(StepLoopCounter, CountsAnAllocation) {
  const long before = allocation_count();
  g_escape.resize(g_escape.size() + 100);
  EXPECT_GE(allocation_count() - before, 1);
}

INSTANTIATE_TEST_SUITE_P(
    ShippedScenariosAndControllers, StepLoop,
    ::testing::Values(
        Case{"paper_nominal", "paper-nominal.toml", {}},
        Case{"paper_disturbed", "paper-disturbed.toml", {}},
        Case{"robust_nominal", "robust-nominal.toml", {}},
        Case{"robust_disturbed", "robust-disturbed.toml", {}},
        Case{"smc", "paper-disturbed.toml", {"depth.controller=smc", "heading.controller=smc"}},
        Case{"pid", "paper-disturbed.toml", {"depth.controller=pid", "heading.controller=pid"}},
        Case{"integral_smc",
             "paper-disturbed.toml",
             {"depth.controller=integral_smc", "heading.controller=integral_smc"}},
        Case{"fixed", "paper-disturbed.toml", {"depth.controller=fixed"}},
        Case{"sensor_noise", "robust-disturbed.toml", {"sensors.z_m=0.05", "sensors.psi_deg=0.5"}},
        // the navigation filters, on sensors sampled at their own rates
        Case{"kalman",
             "robust-disturbed.toml",
             {"estimator.kind=kalman", "sensors.z_m=0.02", "sensors.depth_rate_hz=10"}},
        Case{
            "complementary",
            "robust-disturbed.toml",
            {"estimator.kind=complementary", "sensors.r_deg_s=0.2", "sensors.attitude_rate_hz=20"}},
        // a computation delay, deadband and quantization of the fins, a rate limit
        Case{"autopilot_20hz", "autopilot-20hz.toml", {}},
        Case{"delay_within_a_period",
             "robust-disturbed.toml",
             {"simulation.computation_delay_s=0.03"}},
        // the whole flight-ready loop: 20 Hz, delay, lagging servos, the servo model, Kalman
        Case{"flight_ready", "flight-ready.toml", {}},
        // the benchmarks' loop: actuator lag, noisy sensors, the linear Kalman filter
        Case{"ball_beam_flight_ready", "ball-beam-flight-ready.toml", {}, {"r"}},
        Case{"cart_pole_flight_ready",
             "cart-pole-flight-ready.toml",
             {"cart.sensors.rate_hz=50"},
             {"x", "theta"}},
        Case{"tora_flight_ready", "tora-flight-ready.toml", {}, {"xi"}},
        // the loop broken at the stern planes' command, as afsmc margins breaks it
        Case{"loop_broken", "flight-ready.toml", {}, {"z", "psi"}, true}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      return std::string(param_info.param.name);
    });

}  // namespace
