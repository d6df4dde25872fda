// Sensor noise: seeded Gaussian white noise on what the autopilots measure, from streams apart
// from the ocean current's; the log and the metrics keep the true state.
#include "plants/remus100/sensor_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "afsmc/make_run.hpp"
#include "plants/remus100/assemble.hpp"
#include "remus_scenarios.hpp"

namespace {

using afsmc::Scenario;
using afsmc::plants::remus100::Measurement;
using afsmc::plants::remus100::SensorNoise;
using afsmc::plants::remus100::SensorNoiseParameters;

const Measurement kTruth{10.0, -0.05, 0.01, 0.5, -0.02};

TEST(SensorNoise, ZeroStandardDeviationsPassTheTruthExactly) {
  SensorNoise noise(SensorNoiseParameters{}, 1);
  EXPECT_FALSE(noise.active());
  const Measurement m = noise.measure(kTruth);
  EXPECT_EQ(m.z, kTruth.z);
  EXPECT_EQ(m.theta, kTruth.theta);
}

TEST(SensorNoise, StatisticsPerQuantity) {
  const SensorNoiseParameters p{0.02, 0.001, 0.002, 0.003, 0.004};
  SensorNoise noise(p, 42);
  const auto sigma = p.as_array();
  std::array<double, 5> sum{}, sum2{};
  const int n = 40000;
  for (int k = 0; k < n; ++k) {
    const Measurement m = noise.measure(kTruth);
    const std::array<double, 5> e{m.z - kTruth.z, m.theta - kTruth.theta, m.q - kTruth.q,
                                  m.psi - kTruth.psi, m.r - kTruth.r};
    for (std::size_t i = 0; i < 5; ++i) {
      sum[i] += e[i];
      sum2[i] += e[i] * e[i];
    }
  }
  for (std::size_t i = 0; i < 5; ++i) {
    const double mean = sum[i] / n, sd = std::sqrt(sum2[i] / n - mean * mean);
    EXPECT_LT(std::abs(mean), 4.0 * sigma[i] / std::sqrt(n)) << i;  // 4 standard errors
    EXPECT_NEAR(sd / sigma[i], 1.0, 0.02) << i;
  }
}

TEST(SensorNoise, SeededAndEachQuantityItsOwnStream) {
  SensorNoise a({0.02, 0.001}, 5), b({0.02, 0.001}, 5), c({0.02, 0.001}, 6);
  SensorNoise theta_only({0.0, 0.001}, 5);
  for (int k = 0; k < 100; ++k) {
    const Measurement ma = a.measure(kTruth), mb = b.measure(kTruth), mc = c.measure(kTruth);
    const Measurement mt = theta_only.measure(kTruth);
    EXPECT_EQ(ma.z, mb.z);
    EXPECT_EQ(ma.theta, mb.theta);
    EXPECT_NE(ma.z, mc.z);
    EXPECT_EQ(mt.theta, ma.theta);  // switching the depth noise off leaves θ's realization alone
    EXPECT_EQ(mt.z, kTruth.z);
  }
}

TEST(SensorNoise, RejectsNegativeOrNanDeviations) {
  try {
    SensorNoise bad({0.0, 0.0, 0.0, -0.1}, 1);
    FAIL() << "accepted";
  } catch (const afsmc::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "psi");
  }
  EXPECT_THROW(SensorNoise({std::nan("")}, 1), afsmc::ParameterError);
}

Scenario disturbed_with(const char* depth, const char* heading) {
  Scenario s = afsmc::test::disturbed(30.0);
  s.simulation.log_period_s = s.simulation.control_period_s;
  auto& r = s.config_of<afsmc::plants::remus100::Remus100Plant>();
  r.current.direction_random = true;
  r.current.direction_process = {0.02, 2.0, 120.0, 120.0, 90.0, 150.0};
  r.depth.laws.controller = depth;
  r.heading.laws.controller = heading;
  return s;
}

Scenario noisy(Scenario s) {
  s.config_of<afsmc::plants::remus100::Remus100Plant>().sensors = {0.02, 0.1, 0.2, 0.1, 0.2};
  return s;
}

std::vector<double> column(const afsmc::sim::Run& sim, const char* name) {
  const auto c = sim.trajectory().column(name);
  return {c.begin(), c.end()};
}

using RunPtr = std::unique_ptr<afsmc::sim::Run>;

TEST(RemusNoise, SameSeedSameRunAndTheCurrentIsUntouched) {
  for (const auto& [depth, heading] : {std::pair{"pid", "integral_smc"}, {"afsmc", "pid"}}) {
    const RunPtr clean = afsmc::make_run(disturbed_with(depth, heading)),
                 a = afsmc::make_run(noisy(disturbed_with(depth, heading))),
                 b = afsmc::make_run(noisy(disturbed_with(depth, heading)));
    (void)clean->record();
    clean->run();
    (void)a->record();
    a->run();
    (void)b->record();
    b->run();
    ASSERT_EQ(a->status().code, afsmc::sim::RunStatus::Code::finished);
    for (const char* name : {"z", "theta", "psi", "delta_s", "delta_r_cmd", "s_pitch"})
      EXPECT_EQ(column(*a, name), column(*b, name)) << name;
    // Noise changes what the fins do, not the current's realization.
    EXPECT_NE(column(*a, "delta_s_cmd"), column(*clean, "delta_s_cmd"));
    EXPECT_NE(column(*a, "delta_r_cmd"), column(*clean, "delta_r_cmd"));
    for (const char* name : {"current_n", "current_e", "current_d"})
      EXPECT_EQ(column(*a, name), column(*clean, name)) << name;
    Scenario other = noisy(disturbed_with(depth, heading));
    other.simulation.seed = 2;
    const RunPtr c = afsmc::make_run(other);
    (void)c->record();
    c->run();
    EXPECT_NE(column(*a, "delta_s_cmd"), column(*c, "delta_s_cmd"));
  }
}

// The metrics see the true outputs: the depth IAE recomputed from the logged (true) depth, held
// over each control period (log period = Ts), equals the simulator's.
TEST(RemusNoise, MetricsAndLogUseTheTrueState) {
  const Scenario s = noisy(disturbed_with("pid", "pid"));
  auto sim = afsmc::plants::remus100::make_loop(
      s.config_of<afsmc::plants::remus100::Remus100Plant>(), s.simulation);
  (void)sim.record();
  sim.run();
  const auto z = sim.trajectory().column("z");
  const double Ts = s.simulation.control_period_s;
  double iae = 0;
  for (const double zi : z)
    iae += std::abs(10.0 - zi) * Ts;
  EXPECT_NEAR(sim.metrics(0).iae, iae, 1e-9 * iae);
  // The log's last row is the final (true) state.
  EXPECT_EQ(z.back(), sim.state()[afsmc::plants::remus100::StateIndex::z]);
}

}  // namespace
