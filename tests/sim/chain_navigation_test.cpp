// The benchmarks' loop: ChainSensors (exact when off, the stated noise and hold, seeded), the
// actuator's lag in closed form, the linear Kalman filter of ChainNavigation on its nominal
// linearization and in the loop (closer to the truth than the sensors), and bad keys named.
#include "afsmc/chain/chain_navigation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "afsmc/chain/chain_plant.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "plants/cart_pole/cart_pole.hpp"
#include "rejected_key.hpp"

namespace {

using afsmc::chain::ChainNavigation;
using afsmc::chain::ChainPlant;
using afsmc::chain::ChainSensors;
using afsmc::plants::cart_pole::CartPole;
using State4 = Eigen::Matrix<double, 4, 1>;

const std::filesystem::path kScenarios = std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios";

TEST(ChainSensors, OffTheyReadTheStateExactlyAndDrawNothing) {
  ChainSensors<4> off;
  EXPECT_FALSE(off.active());
  const State4 q(0.1, -0.2, 0.3, -0.4);
  for (int k = 0; k < 3; ++k) {
    const auto m = off.measure(q);
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(m[static_cast<std::size_t>(i)], q[i]);
  }
}

TEST(ChainSensors, TheirNoiseHasTheStatedSpreadAndIsHeldBetweenSamples) {
  const std::array<double, 4> sigma{0.0, 0.01, 0.5, 2.0};
  ChainSensors<4> s(sigma, 3, 7);
  ChainSensors<4> again(sigma, 3, 7);
  const State4 q(1.0, 2.0, 3.0, 4.0);
  std::array<double, 4> sum{}, sum2{};
  std::array<double, 4> last{};
  const int n = 60000;
  for (int k = 0; k < n; ++k) {
    const auto m = s.measure(q);
    const auto m2 = again.measure(q);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(m[i], m2[i]);  // the same seed, the same readings
      if (k % 3 != 0) {
        EXPECT_EQ(m[i], last[i]);  // held between the samples
      }
      last[i] = m[i];
      if (k % 3 == 0) {
        sum[i] += m[i] - q[static_cast<Eigen::Index>(i)];
        sum2[i] += std::pow(m[i] - q[static_cast<Eigen::Index>(i)], 2);
      }
    }
  }
  const double samples = n / 3.0;
  EXPECT_EQ(sum2[0], 0.0);  // σ = 0: exact
  for (std::size_t i = 1; i < 4; ++i) {
    const double mean = sum[i] / samples;
    const double sd = std::sqrt(sum2[i] / samples - mean * mean);
    EXPECT_NEAR(sd, sigma[i], 0.02 * sigma[i]) << i;
    EXPECT_LT(std::abs(mean), 4.0 * sigma[i] / std::sqrt(samples)) << i;
  }
  ChainSensors<4> other(sigma, 3, 8);
  EXPECT_NE(other.measure(q)[1], ChainSensors<4>(sigma, 3, 7).measure(q)[1]);
}

TEST(ChainPlant, TheActuatorsLagIsExactAndFollowsTheLimit) {
  const CartPole cart_pole{afsmc::plants::cart_pole::CartPoleParameters{}};
  const double T = 0.02, h = 0.001, limit = cart_pole.channel().actuator_limit;
  ChainPlant<CartPole> plant(cart_pole, State4::Zero(), {}, T);
  for (int k = 1; k <= 100; ++k) {
    const double u = plant.actuate(3.0 * limit, h);  // clipped to the limit, then lagged
    EXPECT_NEAR(u, limit * (1.0 - std::exp(-k * h / T)), 1e-12 * limit) << k;
  }
  ChainPlant<CartPole> ideal(cart_pole, State4::Zero());
  EXPECT_EQ(ideal.actuate(0.5, h), 0.5);
  EXPECT_THROW(ChainPlant<CartPole>(cart_pole, State4::Zero(), {}, -1.0), afsmc::ParameterError);
}

TEST(ChainNavigation, ItsModelIsTheNominalLinearizationAtTheOrigin) {
  const CartPole cart_pole{afsmc::plants::cart_pole::CartPoleParameters{}};
  const ChainNavigation<CartPole> kf(cart_pole, {0.0, 0.1, 0.0, 0.5}, {0.01, 0.01, 0.01, 0.01}, 1,
                                     0.01);
  ASSERT_TRUE(kf.filtering());
  // Φ = e^(A·Ts): for small Ts, (Φ − I)/Ts → A; the cart–pole's A has ẋ = x_dot, θ̇ = θ_dot and
  // the gravity terms of the textbook (tests/plant/chain_physics_test.cpp checks them exactly).
  const auto& Phi = kf.filter()->transition();
  EXPECT_NEAR(Phi(0, 1), 0.01, 1e-4);
  EXPECT_NEAR(Phi(2, 3), 0.01, 1e-4);
  const double h = 1e-6;
  const State4 e = State4::Unit(2) * h;
  const double a32 = (cart_pole.dynamics(e, 0.0)[3] - cart_pole.dynamics(-e, 0.0)[3]) / (2 * h);
  EXPECT_GT(a32, 0.0);  // upright: gravity tips the pole further
  EXPECT_NEAR((Phi(3, 2)) / 0.01, a32, 0.01 * a32);
  EXPECT_FALSE(ChainNavigation<CartPole>().filtering());
}

TEST(ChainNavigation, InTheLoopTheEstimateIsCloserToTheTruthThanTheSensors) {
  // cart-pole-flight-ready.toml: σ = 1 mm, 0.01 m/s, 1 mrad, 0.01 rad/s.
  const auto run = afsmc::io::prepare_run(kScenarios / "cart-pole-flight-ready.toml", {});
  const auto& log = run->record();
  run->run();
  ASSERT_EQ(run->status().code, afsmc::sim::RunStatus::Code::finished);
  const double sigma[] = {0.001, 0.01, 0.001, 0.01};
  const char* truth[] = {"x", "x_dot", "theta", "theta_dot"};
  const auto t = log.column("t");
  for (int i = 0; i < 4; ++i) {
    const auto x = log.column(truth[i]);
    const auto x_hat = log.column(std::string(truth[i]) + "_hat");
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= 15.0) {
        sum += std::pow(x_hat[k] - x[k], 2);
        ++n;
      }
    EXPECT_LT(std::sqrt(sum / n), 0.7 * sigma[i]) << truth[i];
  }
}

TEST(ChainNavigation, BadKeysAreNamed) {
  const auto file = kScenarios / "cart-pole.toml";
  const auto rejects = [&](const std::vector<std::string>& sets, const std::string& key) {
    expect_rejected_naming(file, sets, key);
  };
  rejects({"cart.sensors.noise=[0.1,0.1,0.1]"}, "cart.sensors.noise");
  rejects({"cart.sensors.noise=[0.1,-0.1,0.1,0.1]"}, "cart.sensors.noise");
  rejects({"cart.sensors.rate_hz=30"}, "cart.sensors.rate_hz");  // 1/30 s is not 3·0.01 s
  rejects({"cart.estimator.kind=kalman", "cart.sensors.noise=[0.1,0.1,0.1,0.1]"},
          "cart.estimator.process_noise");
  rejects({"cart.estimator.kind=kalman", "cart.sensors.noise=[0.1,0,0.1,0.1]",
           "cart.estimator.process_noise=[0,1,0,1]"},
          "cart.sensors.noise");
  rejects({"cart.actuator_time_constant_s=-0.1"}, "cart.actuator_time_constant_s");
}

}  // namespace
