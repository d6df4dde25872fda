// The hot path allocates nothing: global operator new is counted around controller steps,
// surface evaluations, fuzzy inference, sensor noise and whole simulator steps (constructed
// before counting). Its own executable, linked with tests/support/allocation_counter.cpp.
#include <gtest/gtest.h>

#include <vector>

#include "afsmc/control/afsmc_channel.hpp"
#include "afsmc/control/integral_smc_channel.hpp"
#include "afsmc/control/pid_channel.hpp"
#include "afsmc/control/smc_channel.hpp"
#include "afsmc/make_run.hpp"
#include "allocation_counter.hpp"
#include "plants/remus100/depth_outer_loop.hpp"
#include "plants/remus100/reduced_pitch_model.hpp"
#include "plants/remus100/sensor_noise.hpp"
#include "plants/remus100/surfaces.hpp"

namespace {

std::vector<double> g_escape;  // a global the compiler cannot elide allocations for

TEST(NoAllocation, CounterWorks) {
  EXPECT_GE(allocations_during([] { g_escape.resize(g_escape.size() + 100); }), 1);
}

TEST(NoAllocation, AfsmcStepSurfacesAndFuzzyInference) {
  afsmc::AfsmcParameters p;
  p.partition = afsmc::GaussianPartition::evenly_spaced(6, 1.0);
  p.b0 = afsmc::RuleVector::Zero(6);
  p.boundary_layer = 0.05;
  p.freeze_on_saturation = true;
  p.u_max = 0.24;
  afsmc::AfsmcState x = afsmc::initial_state(p);
  const afsmc::LinearSurface pitch = afsmc::plants::remus100::pitch_surface(0.15, 1.0, 1.54);
  const afsmc::LinearSurface yaw = afsmc::plants::remus100::yaw_surface(1.0);
  const afsmc::plants::remus100::ReducedPitchModel model({}, 1.54);
  afsmc::SmcState smc_state;
  double sink = 0.0;
  const long n = allocations_during([&] {
    for (int k = 0; k < 10000; ++k) {
      const double z = 0.001 * k;
      const double s =
          pitch(afsmc::plants::remus100::pitch_errors(10.0, z, 0.0, -0.02, 0.0, 0.01)) +
          yaw(afsmc::plants::remus100::yaw_errors(0.5, 0.1 * k, 0.0, 0.0));
      sink += afsmc::step(p, x, s, 0.01).u;
      sink += afsmc::step(afsmc::SmcParameters{0.1}, smc_state, s, {0.2, 1.5}).u;
      sink += model.derivative({z, 0.01, 0.0}, 0.1)[2];
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(NoAllocation, BaselineStepsAndSensorNoise) {
  const afsmc::PidParameters pid{10.345, 0.21, 5.0, 1.0, 0.24};
  const afsmc::plants::remus100::DepthLoopParameters outer{-0.772, 0.05, 0.35};
  const afsmc::IntegralSmcParameters ismc{1.0, 2.0, 0.05, 0.1, true, 0.24};
  afsmc::PidState pid_state;
  afsmc::plants::remus100::DepthLoopState outer_state;
  afsmc::IntegralSmcState ismc_state;
  afsmc::plants::remus100::SensorNoise noise({0.02, 0.001, 0.002, 0.003, 0.004}, 3);
  double sink = 0.0;
  const long n = allocations_during([&] {
    for (int k = 0; k < 10000; ++k) {
      const afsmc::plants::remus100::Measurement m =
          noise.measure({0.001 * k, -0.02, 0.01, 0.5, 0.0});
      const auto c = afsmc::plants::remus100::pitch_command(outer, outer_state, 10.0 - m.z);
      const auto u = afsmc::step(pid, pid_state, c.theta_d - m.theta, -m.q, 0.01);
      (void)afsmc::plants::remus100::advance(outer, outer_state, c, 10.0 - m.z, 0.01,
                                             afsmc::saturation_side(u.u_unsaturated, pid.u_max),
                                             1.0);
      sink += u.u + afsmc::step(ismc, ismc_state, {0.5 - m.psi, -m.r, 0.0}, {0.1, -1.7}, 0.01).u;
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

// ~1000 control periods of fully assembled runs (every new law, sensor noise on, the random
// current with a random direction), constructed before counting.
TEST(NoAllocation, SimulatorStepsWithBaselinesAndNoise) {
  for (const auto& [depth, heading] :
       {std::pair{"pid", "integral_smc"}, {"integral_smc", "pid"}, {"afsmc", "smc"}}) {
    afsmc::Scenario s;
    s.simulation.duration_s = 20.0;
    auto& r = s.config_of<afsmc::plants::remus100::Remus100Plant>();
    r.vehicle.fin_coefficient_factor = 2.0;
    r.current.model = afsmc::plants::remus100::CurrentModel::gauss_markov;
    r.current.speed = {0.05, 0.03, 0.3, 0.3, 0.0, 0.6};
    r.current.direction_random = true;
    r.current.direction_process = {0.02, 2.0, 120.0, 120.0, 90.0, 150.0};
    r.sensors = {0.02, 0.1, 0.2, 0.1, 0.2};
    r.depth.laws.controller = depth;
    r.heading.laws.controller = heading;
    r.depth.outer_loop("pid")->outer_integral_gain = 0.05;
    r.depth.laws.get<afsmc::PidLaw>().ti_s = 5.0;
    const auto sim = afsmc::make_run(s);
    int steps = 0;
    const long n = allocations_during([&] {
      while (steps < 1000 && sim->step())
        ++steps;
    });
    EXPECT_EQ(steps, 1000) << depth << "/" << heading;
    EXPECT_EQ(n, 0) << depth << "/" << heading;
  }
}

// ~1000 control periods of every plant of the registry (afsmc::Plants) with the AFSMC and with the
// SMC on every channel (the benchmarks on their nonlinear chain surfaces, nested duals), its
// defaults otherwise, constructed before counting.
TEST(NoAllocation, EveryPlantStepsWithEachSlidingLaw) {
  for (const afsmc::PlantId plant : afsmc::kPlantIds)
    for (const char* law : {"afsmc", "smc"}) {
      afsmc::Scenario s;
      s.plant = plant;
      s.config = afsmc::default_config(plant);
      std::visit(
          [&](auto& c) {
            if constexpr (requires { chain_channel(c); }) chain_channel(c).laws.controller = law;
            if constexpr (requires {
                            c.depth.laws;
                            c.heading.laws;
                          })
              c.depth.laws.controller = c.heading.laws.controller = law;
          },
          s.config);
      const auto sim = afsmc::make_run(s);
      int steps = 0;
      const long n = allocations_during([&] {
        while (steps < 1000 && sim->step())
          ++steps;
      });
      EXPECT_EQ(steps, 1000) << afsmc::kPlants.name(plant) << "/" << law;
      EXPECT_EQ(n, 0) << afsmc::kPlants.name(plant) << "/" << law;
    }
}

}  // namespace
