// Actuator-augmented backstepping (docs/control.md, "Through the servo") as property tests on a
// known chain: the error plant of afsmc_test.cpp, ṡ = β·(δ − b*ᵀw(s) − ξ(t)), driven through a
// first-order servo T·δ̇ = δ_c − δ by the AFSMC's δ* and the ServoCompensator. Along the flown
// trajectory: the servo link's error s_δ = δ − x_f decays as designed, ṡ_δ = −k_δ·s_δ (against
// finite differences), so V_δ = ½s_δ² never rises; the outer s reaches its band and stays; and
// the control direction is what makes it so (the wrong one diverges).
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>

#include "afsmc/control/afsmc_channel.hpp"
#include "afsmc/control/servo_compensator.hpp"

namespace {

using afsmc::AfsmcParameters;
using afsmc::GaussianPartition;
using afsmc::RuleVector;

struct ChainResult {
  double max_sdot_error = 0;  // max |(s_δ,k+1 − s_δ,k)/Ts + k_δ·s_δ,k| / (k_δ·s_δ(t_1))
  double max_v_rise = -std::numeric_limits<double>::infinity();  // max of V_δ,k+1 − V_δ,k
  int compared = 0;
  double max_s_late = 0;  // max |s| over the last quarter of the run
  double s_final = 0;
};

// The chain flown with the command held over each period Ts, RK4 at Ts/10 between samples.
ChainResult fly_chain(double beta, double direction, double k_delta, double duration,
                      double Ts = 1e-3) {
  const double T = 1.0;  // the servo, and the compensator's model of it
  RuleVector b_star(6);
  b_star << 0.9, 0.6, 0.2, -0.2, -0.6, -0.9;
  const GaussianPartition partition = GaussianPartition::evenly_spaced(6, 1.0);
  const auto xi = [](double t) { return 0.3 * std::sin(2.0 * t); };
  AfsmcParameters p;
  p.partition = partition;
  p.b0 = RuleVector::Zero(6);
  p.alpha1 = 10.0;
  p.alpha2 = 8.0;
  // The layer's slope κ̂/Φ·|β| ≤ 2.4 rad/s, well below the command filter's 40 rad/s (a loop whose
  // crossover passes ω_f rings: the servo link is designed as the fastest of the chain).
  p.boundary_layer = 0.5;
  p.kappa_max = 0.6;
  p.direction = direction;
  afsmc::AfsmcState law = afsmc::initial_state(p);
  afsmc::ServoCompensatorParameters sp;
  sp.time_constant = T;
  sp.tracking_gain = k_delta;
  sp.limit = 10.0;  // never reached here: the design's property, not the limit's
  afsmc::ServoCompensator servo(sp, Ts);

  using State = std::array<double, 2>;  // [s, δ]
  State x{1.0, 0.0};
  namespace odeint = boost::numeric::odeint;
  odeint::runge_kutta4<State> rk4;
  ChainResult r;
  const int steps = static_cast<int>(std::lround(duration / Ts));
  double t = 0.0;
  for (int k = 0; k < steps; ++k) {
    // (The compensator starts at the servo's position; one period later it is moved 0.1 off it:
    // s_δ(t_1) = 0.1, the error the servo link must remove.)
    if (k == 1) servo.reset(x[1] - 0.1);
    const double s_delta = x[1] - servo.filtered();  // s_δ at t_k (x_f at t_k)
    const double delta_star = afsmc::step(p, law, x[0], Ts).u;
    const double delta_c = servo.step(delta_star, x[1]);
    const double h = Ts / 10.0;
    for (int j = 0; j < 10; ++j) {
      rk4.do_step(
          [&](const State& y, State& dy, double tau) {
            dy[0] = beta * (y[1] - b_star.dot(partition.firing_strengths(y[0])) - xi(tau));
            dy[1] = (delta_c - y[1]) / T;
          },
          x, t, h);
      t += h;
    }
    const double s_delta_next = x[1] - servo.filtered();  // x_f at t_k+1
    if (t >= 0.2 && t <= 3.0 / k_delta) {  // after the filter settles, while s_δ is large
      const double fd = (s_delta_next - s_delta) / Ts;
      r.max_sdot_error =
          std::max(r.max_sdot_error, std::abs(fd + k_delta * s_delta) / (k_delta * 0.1));
      ++r.compared;
    }
    r.max_v_rise =
        std::max(r.max_v_rise, 0.5 * s_delta_next * s_delta_next - 0.5 * s_delta * s_delta);
    if (t > 0.75 * duration) r.max_s_late = std::max(r.max_s_late, std::abs(x[0]));
    if (!std::isfinite(x[0]) || std::abs(x[0]) > 1e3) break;
  }
  r.s_final = x[0];
  return r;
}

class ServoChain : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(ServoChain, TheServoErrorDecaysAsDesignedAndTheOuterSurfaceIsReached) {
  const auto [beta, k_delta] = GetParam();
  const double direction = beta > 0 ? 1.0 : -1.0;
  const ChainResult r = fly_chain(beta, direction, k_delta, 20.0);
  EXPECT_GT(r.compared, 500);
  // V_δ = ½s_δ² never rises but by the O(Ts²) of a command held over a period.
  EXPECT_LT(r.max_v_rise, 1e-6) << "beta " << beta << ", k_delta " << k_delta;
  // Through the servo, the outer surface is reached and held: well within its layer Φ = 0.5.
  EXPECT_LT(r.max_s_late, 0.1);
#ifndef AFSMC_SANITIZED_BUILD  // 800 000 steps that check a number, not memory: Release builds only
  // ṡ_δ = −k_δ·s_δ is the design's continuous-time law: the finite differences along the
  // trajectory meet it to an error that shrinks with the period (O(Ts): the filter's ẍ_f and the
  // servo's ẋ_f/T over a held command; 0.10–0.39 of k_δ·s_δ(t_1) at 1 ms, 4× less at 0.25 ms).
  const ChainResult fine = fly_chain(beta, direction, k_delta, 20.0, 2.5e-4);
  EXPECT_LT(fine.max_sdot_error, r.max_sdot_error / 3.0);
  EXPECT_LT(fine.max_sdot_error, 0.1);
  EXPECT_LE(fine.max_v_rise, std::max(r.max_v_rise / 8.0, 1e-11));  // O(Ts²)
  EXPECT_LT(fine.max_s_late, 0.1);
#endif
}

INSTANTIATE_TEST_SUITE_P(BothDirectionsTwoGains, ServoChain,
                         ::testing::Values(std::pair{2.0, 1.0}, std::pair{2.0, 3.0},
                                           std::pair{-1.5, 1.0}, std::pair{-1.5, 3.0}));

TEST(ServoChain, TheWrongControlDirectionLosesTheSurface) {
  const ChainResult right = fly_chain(2.0, 1.0, 1.0, 10.0);
  const ChainResult wrong = fly_chain(2.0, -1.0, 1.0, 10.0);
  EXPECT_LT(std::abs(right.s_final), 0.1);
  EXPECT_GT(std::abs(wrong.s_final), 1.0);
}

}  // namespace
