// Sensor noise: seeded Gaussian white noise on what the autopilots measure, from streams apart
// from the ocean current's; the log and the metrics keep the true state. Biases, their random
// walks and each sensor's own sample rate.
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

TEST(SensorNoise, AConstantBiasIsAddedExactly) {
  SensorNoiseParameters p;
  p.bias = {0.3, 0.01, -0.002, 0.02, 0.001};
  SensorNoise sensors(p, 1);
  EXPECT_TRUE(sensors.active());
  for (int k = 0; k < 3; ++k) {
    const Measurement m = sensors.measure(kTruth);
    EXPECT_EQ(m.z, kTruth.z + 0.3);
    EXPECT_EQ(m.theta, kTruth.theta + 0.01);
    EXPECT_EQ(m.q, kTruth.q - 0.002);
    EXPECT_EQ(m.psi, kTruth.psi + 0.02);
    EXPECT_EQ(m.r, kTruth.r + 0.001);
  }
}

TEST(SensorNoise, EachSensorSamplesAtItsRateAndHolds) {
  // Depth every 4 periods, attitude every 2, rates every period: a reading changes only at its
  // sensor's samples, to the truth of then.
  SensorNoiseParameters p;
  p.depth_every = 4;
  p.attitude_every = 2;
  SensorNoise sensors(p, 1);
  for (int k = 0; k < 12; ++k) {
    const double t = k;
    const Measurement m = sensors.measure({t, 10 + t, 20 + t, 30 + t, 40 + t});
    EXPECT_EQ(m.z, 4.0 * (k / 4)) << k;
    EXPECT_EQ(m.theta, 10.0 + 2 * (k / 2)) << k;
    EXPECT_EQ(m.psi, 30.0 + 2 * (k / 2)) << k;
    EXPECT_EQ(m.q, 20.0 + t) << k;
    EXPECT_EQ(m.r, 40.0 + t) << k;
  }
}

TEST(SensorNoise, ABiasWalksWithTheVarianceOfItsRate) {
  // b(t_n) − b(0) is the sum of n − 1 steps σ_b·√(every·Ts)·N(0, 1): over 4000 seeded runs its
  // variance is σ_b²·(n − 1)·every·Ts (the estimate's spread: √(2/4000) = 2.2 %), its mean 0.
  SensorNoiseParameters p;
  p.bias_walk.r = 0.01;  // rad/s/√s
  p.rate_every = 2;
  const double Ts = 0.01;
  const int samples = 50;  // readings, 100 control periods
  double sum = 0.0, sum2 = 0.0;
  const int runs = 4000;
  for (int seed = 0; seed < runs; ++seed) {
    SensorNoise sensors(p, static_cast<std::uint64_t>(seed), Ts);
    Measurement m;
    for (int k = 0; k < 2 * samples; ++k)
      m = sensors.measure(kTruth);
    const double b = m.r - kTruth.r;
    EXPECT_EQ(m.z, kTruth.z);  // the other quantities untouched
    sum += b;
    sum2 += b * b;
  }
  const double expected = 0.01 * 0.01 * (samples - 1) * 2 * Ts;
  const double mean = sum / runs;
  EXPECT_NEAR(sum2 / runs - mean * mean, expected, 0.08 * expected);
  EXPECT_NEAR(mean, 0.0, 4.0 * std::sqrt(expected / runs));
}

TEST(SensorNoise, BiasesAndRatesLeaveTheNoiseRealizationAlone) {
  // The walks draw from their own generators: the white noise of a quantity is the same with
  // and without a walk on it (the difference is the walk alone, the same on every quantity).
  SensorNoiseParameters white;
  white.psi = 0.003;
  SensorNoiseParameters walking = white;
  walking.bias_walk.psi = 0.001;
  walking.bias.z = 1.0;
  SensorNoise a(white, 9), b(walking, 9);
  const Measurement first_a = a.measure(kTruth), first_b = b.measure(kTruth);
  EXPECT_EQ(first_a.psi, first_b.psi);  // the first reading: no walk yet
  EXPECT_EQ(first_b.z, kTruth.z + 1.0);
  double moved = 0.0;
  for (int k = 0; k < 100; ++k)
    moved = std::max(moved, std::abs(b.measure(kTruth).psi - a.measure(kTruth).psi));
  EXPECT_GT(moved, 0.0);
}

TEST(SensorNoise, RejectsBadBiasesWalksAndRates) {
  const auto rejects = [](SensorNoiseParameters p, const char* name) {
    try {
      const SensorNoise s(p, 1);
      ADD_FAILURE() << name << " accepted";
    } catch (const afsmc::ParameterError& e) {
      EXPECT_EQ(e.parameter(), name);
    }
  };
  SensorNoiseParameters p;
  p.bias.theta = std::nan("");
  rejects(p, "theta_bias");
  p = {};
  p.bias_walk.q = -1e-3;
  rejects(p, "q_bias_walk");
  p = {};
  p.depth_every = 0;
  rejects(p, "depth_every");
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
