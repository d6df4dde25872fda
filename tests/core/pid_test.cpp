// PID baselines: the standard-form PID with conditional-integration anti-windup, the outer depth
// loop of the successive-loop depth autopilot, and both flown on the reduced models with
// Prestero's fin signs (+δs pitches the nose down, +δr turns to port).
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>

#include "afsmc/control/pid_channel.hpp"
#include "afsmc/math/angle.hpp"
#include "plants/remus100/depth_outer_loop.hpp"
#include "plants/remus100/reduced_pitch_model.hpp"
#include "plants/remus100/reduced_yaw_model.hpp"

namespace {

using afsmc::deg2rad;
using afsmc::PidParameters;
using afsmc::PidState;
using afsmc::plants::remus100::DepthLoopParameters;
using afsmc::plants::remus100::DepthLoopState;
namespace odeint = boost::numeric::odeint;

template <typename State>
using Rk4 = odeint::runge_kutta4<State, double, State, double, odeint::vector_space_algebra>;

std::string parameter_of(const auto& invalid) {
  try {
    invalid.validate();
  } catch (const afsmc::ParameterError& e) {
    return e.parameter();
  }
  return "(accepted)";
}

TEST(PidParameters, ValidationNamesTheParameter) {
  EXPECT_NO_THROW(PidParameters{}.validate());
  EXPECT_EQ(parameter_of(PidParameters{0.0}), "kp");
  EXPECT_EQ(parameter_of(PidParameters{1.0, -0.1}), "td");
  EXPECT_EQ(parameter_of(PidParameters{1.0, 0.0, 0.0}), "ti");
  EXPECT_EQ(parameter_of(PidParameters{1.0, 0.0, std::nan("")}), "ti");
  EXPECT_EQ(parameter_of(PidParameters{1.0, 0.0, 5.0, 0.5}), "direction");
  EXPECT_EQ(parameter_of(PidParameters{1.0, 0.0, 5.0, 1.0, 0.0}), "u_max");
}

TEST(PidChannel, StandardFormAndDirection) {
  PidParameters p{2.0, 0.5, 4.0, 1.0};
  PidState x;
  x.integral = 0.8;
  // u = −d·Kp·(e + Td·ė + ∫e/Ti) = −2·(0.3 + 0.5·(−0.1) + 0.8/4).
  EXPECT_DOUBLE_EQ(afsmc::step(p, x, 0.3, -0.1, 0.01).u, -2.0 * (0.3 - 0.05 + 0.2));
  EXPECT_DOUBLE_EQ(x.integral, 0.8 + 0.01 * 0.3);  // forward Euler over the period
  p.direction = -1.0;
  PidState y;
  EXPECT_DOUBLE_EQ(afsmc::step(p, y, 0.3, 0.0, 0.01).u, 2.0 * 0.3);
  PidParameters pd{2.0, 0.5};  // Ti = ∞: no integral, nothing accumulates
  PidState z;
  (void)afsmc::step(pd, z, 0.3, 0.0, 0.01);
  EXPECT_EQ(z.integral, 0.0);
}

TEST(PidChannel, AntiWindupFreezesTheIntegralOnlyTowardsTheSaturation) {
  const PidParameters p{10.0, 1.0, 2.0, 1.0, 0.2};
  PidState x;
  // e = 0.1: u = −1.0 lies beyond −u_max, and a growing ∫e would push it further down.
  for (int k = 0; k < 100; ++k) {
    const auto out = afsmc::step(p, x, 0.1, 0.0, 0.01);
    EXPECT_DOUBLE_EQ(out.u, -0.2);
    EXPECT_FALSE(out.integrated);
  }
  EXPECT_EQ(x.integral, 0.0);
  // Still saturated low (the derivative term, u = −10·(−0.01 + 0.1) = −0.9), but e < 0: the
  // integral now pulls u out of the saturation, so it integrates.
  const auto out = afsmc::step(p, x, -0.01, 0.1, 0.01);
  EXPECT_DOUBLE_EQ(out.u, -0.2);
  EXPECT_TRUE(out.integrated);
  EXPECT_DOUBLE_EQ(x.integral, -0.0001);
}

TEST(PidChannel, InvalidSampleHoldsTheCommand) {
  const PidParameters p{1.0, 0.1, 3.0};
  PidState x;
  const double u = afsmc::step(p, x, 0.2, 0.0, 0.01).u;
  const double integral = x.integral;
  for (const auto& [e, de, Ts] :
       {std::tuple{std::nan(""), 0.0, 0.01}, {0.1, INFINITY, 0.01}, {0.1, 0.0, 0.0}}) {
    const auto out = afsmc::step(p, x, e, de, Ts);
    EXPECT_FALSE(out.valid);
    EXPECT_EQ(out.u, u);
  }
  EXPECT_EQ(x.integral, integral);
}

TEST(DepthOuterLoop, NoseDownAboveTheDepthClampedAndValidated) {
  const afsmc::plants::remus100::DepthLoopParameters p{-0.772, 0.0, deg2rad(20.0)};
  afsmc::plants::remus100::DepthLoopState x;
  // Prestero's θ_d = γ·(z_d − z): 0.1 m above the depth → 0.0772 rad nose down.
  EXPECT_DOUBLE_EQ(afsmc::plants::remus100::pitch_command(p, x, 0.1).theta_d, -0.0772);
  EXPECT_DOUBLE_EQ(afsmc::plants::remus100::pitch_command(p, x, 10.0).theta_d, -deg2rad(20.0));
  EXPECT_DOUBLE_EQ(afsmc::plants::remus100::pitch_command(p, x, -10.0).theta_d, deg2rad(20.0));
  EXPECT_TRUE(std::isnan(afsmc::plants::remus100::pitch_command(p, x, std::nan("")).theta_d));
  EXPECT_EQ(parameter_of(afsmc::plants::remus100::DepthLoopParameters{0.5}), "gamma");
  EXPECT_EQ(parameter_of(afsmc::plants::remus100::DepthLoopParameters{-0.5, -1.0}),
            "integral_gain");
  EXPECT_EQ(parameter_of(afsmc::plants::remus100::DepthLoopParameters{-0.5, 0.0, 2.0}),
            "theta_max");
}

TEST(DepthOuterLoop, IntegralAntiWindup) {
  const afsmc::plants::remus100::DepthLoopParameters p{-0.5, 0.1, deg2rad(20.0)};
  afsmc::plants::remus100::DepthLoopState x;
  // Within the limits: ∫z̃ += Ts·z̃.
  auto c = afsmc::plants::remus100::pitch_command(p, x, 0.2);
  EXPECT_TRUE(afsmc::plants::remus100::advance(p, x, c, 0.2, 0.01, 0, 1.0));
  EXPECT_DOUBLE_EQ(x.integral.value, 0.002);
  // θ_d clamped at −θ_max and the integral would push it further down: frozen.
  c = afsmc::plants::remus100::pitch_command(p, x, 5.0);
  EXPECT_FALSE(afsmc::plants::remus100::advance(p, x, c, 5.0, 0.01, 0, 1.0));
  // Above the depth the integral lowers θ_d, which with d = +1 raises the fin (∂u/∂θ_d ~ −d):
  // frozen at +u_max, free at −u_max.
  c = afsmc::plants::remus100::pitch_command(p, x, 0.2);
  EXPECT_FALSE(afsmc::plants::remus100::advance(p, x, c, 0.2, 0.01, +1, 1.0));
  EXPECT_TRUE(afsmc::plants::remus100::advance(p, x, c, 0.2, 0.01, -1, 1.0));
  EXPECT_DOUBLE_EQ(x.integral.value, 0.004);
  // No integral gain: nothing advances.
  afsmc::plants::remus100::DepthLoopState y;
  EXPECT_FALSE(afsmc::plants::remus100::advance({-0.5, 0.0}, y, c, 0.2, 0.01, 0, 1.0));
}

// Prestero's depth autopilot (γ, Kp, td of data/remus100-prestero2001.csv) on the reduced pitch
// model of Eq. (71): the signs must take it down to 10 m; without integral action it settles
// where the fin that balances f5(0, 0) (the W − B and metacentric terms at θ = 0) leaves the
// inner loop an error e_θ = −δs/Kp, i.e. z̃ = (θ_d at rest)/γ.
TEST(PidDepthAutopilot, PresteroGainsOnTheReducedPitchModel) {
  const afsmc::plants::remus100::ReducedPitchModel model({}, 1.54);
  ASSERT_LT(model.g52(), 0.0);  // +δs: nose down
  const double limit = deg2rad(13.6), Ts = 0.01, z_d = 10.0;
  const afsmc::plants::remus100::DepthLoopParameters outer{-0.772, 0.0, deg2rad(20.0)};
  const PidParameters inner{10.345, 0.21, PidParameters::kInf, 1.0, limit};
  outer.validate();
  inner.validate();
  afsmc::plants::remus100::DepthLoopState xo;
  PidState xi;
  afsmc::plants::remus100::ReducedPitchModel::State x{0.0, 0.0, 0.0};
  Rk4<afsmc::plants::remus100::ReducedPitchModel::State> rk4;
  double first_fin = 0, min_theta = 0, max_fin = 0;
  for (int k = 0; k < 12000; ++k) {
    const auto c = afsmc::plants::remus100::pitch_command(outer, xo, z_d - x[0]);
    const double fin = afsmc::step(inner, xi, c.theta_d - x[1], -x[2], Ts).u;
    if (k == 0) first_fin = fin;
    max_fin = std::max(max_fin, std::abs(fin));
    rk4.do_step([&](const auto& y, auto& dy, double) { dy = model.derivative(y, fin); }, x, k * Ts,
                Ts);
    min_theta = std::min(min_theta, x[1]);
  }
  EXPECT_GT(first_fin, 0.0);             // above the depth: nose-down fin first
  EXPECT_LT(min_theta, deg2rad(-10.0));  // the dive went through θ
  EXPECT_LE(max_fin, limit);
  const double delta_rest = -model.f5(0.0, 0.0) / model.g52();  // θ = 0 at rest (ż = −u0·θ)
  const double z_error_rest = (-delta_rest / inner.kp) / outer.gamma;
  EXPECT_NEAR(z_d - x[0], z_error_rest, 1e-4);
  EXPECT_NEAR(x[1], 0.0, 1e-5);
}

// The heading PID (the project's gains, docs/baselines.md) on the 2-state yaw model of Eq. (81):
// ψ̃ > 0 asks for a starboard turn, which with Prestero's rudder is δr < 0; the integral removes
// the steady error that a constant yaw-moment bias (a 1° rudder offset) leaves to a PD.
TEST(PidHeadingAutopilot, TurnsTheRightWayAndTheIntegralRemovesABias) {
  const afsmc::plants::remus100::ReducedYawModel model({}, 1.54);
  ASSERT_LT(model.input_gain()[1], 0.0);  // +δr: turns to port
  const double limit = deg2rad(13.6), Ts = 0.01, psi_d = deg2rad(30.0), bias = deg2rad(1.0);
  const auto fly = [&](double ti, double& first_fin, double& max_r) {
    const PidParameters p{2.8, 1.5, ti, 1.0, limit};
    PidState s;
    afsmc::plants::remus100::ReducedYawModel::State x{0.0, 0.0, 0.0};
    Rk4<afsmc::plants::remus100::ReducedYawModel::State> rk4;
    for (int k = 0; k < 9000; ++k) {
      const double fin = afsmc::step(p, s, afsmc::ssa(psi_d - x[0]), -x[2], Ts).u;
      if (k == 0) first_fin = fin;
      rk4.do_step([&](const auto& y, auto& dy, double) { dy = model.derivative(y, fin + bias); }, x,
                  k * Ts, Ts);
      max_r = std::max(max_r, x[2]);
    }
    return afsmc::ssa(psi_d - x[0]);
  };
  double first_fin = 0, max_r = 0;
  const double e_pid = fly(8.0, first_fin, max_r);
  EXPECT_LT(first_fin, 0.0);
  EXPECT_GT(max_r, 0.0);  // turned to starboard
  EXPECT_LT(std::abs(e_pid), deg2rad(0.01));
  double unused = 0, unused_r = 0;
  const double e_pd = fly(PidParameters::kInf, unused, unused_r);
  // PD: at rest the yaw model needs a zero total rudder, −Kp·ψ̃ + bias = 0.
  EXPECT_NEAR(e_pd, bias / 2.8, deg2rad(0.01));
}

}  // namespace
