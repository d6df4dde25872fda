// Fossen's integral sliding mode autopilot (2021, §16.3, Eq. (16.479)) and the Nomoto model it is
// designed on: the sliding dynamics it imposes on its nominal model, the equivalence with
// Fossen's Nomoto form, the anti-windup, and closed loops on the reduced REMUS models.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>
#include <complex>

#include "afsmc/control/integral_smc_channel.hpp"
#include "afsmc/math/angle.hpp"
#include "afsmc/random.hpp"
#include "plants/remus100/depth_outer_loop.hpp"
#include "plants/remus100/nomoto_model.hpp"
#include "plants/remus100/reduced_pitch_model.hpp"
#include "plants/remus100/reduced_yaw_model.hpp"

namespace {

using afsmc::deg2rad;
using afsmc::IntegralSmcParameters;
using afsmc::IntegralSmcState;
using afsmc::NominalAttitudeDynamics;
namespace odeint = boost::numeric::odeint;

template <typename State>
using Rk4 = odeint::runge_kutta4<State, double, State, double, odeint::vector_space_algebra>;

TEST(IntegralSmcParameters, ValidationNamesTheParameter) {
  const auto parameter_of = [](const IntegralSmcParameters& p) -> std::string {
    try {
      p.validate();
    } catch (const afsmc::ParameterError& e) {
      return e.parameter();
    }
    return "(accepted)";
  };
  EXPECT_EQ(parameter_of({}), "(accepted)");
  EXPECT_EQ(parameter_of({0.0}), "lambda");
  EXPECT_EQ(parameter_of({1.0, -1.0}), "k_d");
  EXPECT_EQ(parameter_of({1.0, 1.0, -0.1}), "k_sigma");
  EXPECT_EQ(parameter_of({1.0, 1.0, 0.1, std::nan("")}), "boundary_layer");
  EXPECT_EQ(parameter_of({1.0, 1.0, 0.1, 0.1, true, 0.0}), "u_max");
}

// On the nominal plant ÿ = f + g·u the law gives σ̇ = −K_d·σ − K_σ·sat(σ/Φ): checked by one
// exact step of the double integrator over a short period (f, g constant over it).
TEST(IntegralSmcChannel, ImposesTheSlidingDynamicsOnItsNominalModel) {
  afsmc::Xoshiro256ss rng(7);
  const auto uniform = [&](double a, double b) { return a + (b - a) * afsmc::uniform01(rng); };
  for (int trial = 0; trial < 200; ++trial) {
    const IntegralSmcParameters p{uniform(0.2, 2.0), uniform(0.0, 3.0), uniform(0.0, 0.5),
                                  uniform(0.0, 0.3), false};
    IntegralSmcState x;
    x.integral = uniform(-1.0, 1.0);
    const NominalAttitudeDynamics m{uniform(-1.0, 1.0), uniform(0.5, 2.0) * (trial % 2 ? 1 : -1)};
    const double e = uniform(-0.5, 0.5), de = uniform(-0.3, 0.3);
    const double h = 1e-6;
    const auto out = afsmc::step(p, x, {e, de, 0.0}, m, h);
    // y − y_d = −e evolves with ÿ = f + g·u over h (reference constant): the errors after h.
    const double accel = m.f + m.g * out.u;
    const double y_err = -e + h * (-de) + 0.5 * h * h * accel, y_err_rate = -de + h * accel;
    const double sigma1 = y_err_rate + 2.0 * p.lambda * y_err + p.lambda * p.lambda * x.integral;
    const double expected =
        -p.k_d * out.sigma - p.k_sigma * afsmc::switching(out.sigma, p.boundary_layer);
    EXPECT_NEAR((sigma1 - out.sigma) / h, expected, 1e-5 * (1.0 + std::abs(expected)));
  }
}

// Fossen writes the law for T·ṙ + r = K·δ as δ = (T·ṙ_r + r_r − K_d'·σ − K_σ'·sat(σ/φ))/K with
// r_r = r_d − 2λψ̃ − λ²∫ψ̃, ψ̃ = ψ − ψ_d. With f = −r/T, g = K/T this law is the same for
// K_d' = T·K_d − 1, K_σ' = T·K_σ.
TEST(IntegralSmcChannel, IsFossensNomotoFormOnTheNomotoModel) {
  afsmc::Xoshiro256ss rng(11);
  const auto uniform = [&](double a, double b) { return a + (b - a) * afsmc::uniform01(rng); };
  for (int trial = 0; trial < 200; ++trial) {
    const double T = uniform(0.5, 30.0) * (trial % 3 ? 1 : -1), K = uniform(0.1, 2.0);
    const IntegralSmcParameters p{uniform(0.05, 1.0), uniform(0.0, 3.0), uniform(0.0, 0.2),
                                  uniform(0.01, 0.2), false};
    IntegralSmcState x;
    x.integral = uniform(-1.0, 1.0);
    const double psi_err = uniform(-0.5, 0.5), r = uniform(-0.1, 0.1);  // ψ̃ = ψ − ψ_d, r_d = 0
    const double z = x.integral;
    const double delta =
        afsmc::step(p, x, {-psi_err, -r, 0.0}, {-r / T, K / T}, 0.01).u_unsaturated;
    const double l = p.lambda;
    const double sigma = r + 2.0 * l * psi_err + l * l * z;
    const double r_r = -2.0 * l * psi_err - l * l * z;
    const double r_r_dot = -2.0 * l * r - l * l * psi_err;
    const double fossen = (T * r_r_dot + r_r - (T * p.k_d - 1.0) * sigma -
                           T * p.k_sigma * afsmc::switching(sigma, p.boundary_layer)) /
                          K;
    EXPECT_NEAR(delta, fossen, 1e-12 * (1.0 + std::abs(fossen)));
  }
}

TEST(IntegralSmcChannel, AntiWindupAndInvalidSamples) {
  IntegralSmcParameters p{1.0, 2.0, 0.05, 0.1, true, 0.2};
  IntegralSmcState x;
  const NominalAttitudeDynamics heading{0.0, -1.68};  // g < 0 as REMUS's rudder
  // ψ̃ = ψ_d − ψ = 0.5 > 0: u saturates at −u_max; ∫ỹ (ỹ = −0.5) pushes u by −sgn(g)·ỹ < 0.
  auto out = afsmc::step(p, x, {0.5, 0.0, 0.0}, heading, 0.01);
  EXPECT_EQ(out.u, -0.2);
  EXPECT_FALSE(out.integrated);
  EXPECT_EQ(x.integral, 0.0);
  p.anti_windup = false;  // Fossen's published form integrates regardless
  out = afsmc::step(p, x, {0.5, 0.0, 0.0}, heading, 0.01);
  EXPECT_TRUE(out.integrated);
  EXPECT_DOUBLE_EQ(x.integral, -0.005);
  const double held = x.u;
  for (const NominalAttitudeDynamics m : {NominalAttitudeDynamics{0.0, 0.0}, {std::nan(""), 1.0}}) {
    out = afsmc::step(p, x, {0.1, 0.0, 0.0}, m, 0.01);
    EXPECT_FALSE(out.valid);
    EXPECT_EQ(out.u, held);
  }
  EXPECT_FALSE(afsmc::step(p, x, {0.1, 0.0, 0.0}, heading, -1.0).valid);
  EXPECT_DOUBLE_EQ(x.integral, -0.005);
  EXPECT_EQ(afsmc::control_direction(heading), 1.0);
  EXPECT_EQ(afsmc::control_direction({0.0, 2.0}), -1.0);
}

// The Nomoto reduction of the REMUS yaw model: K is the static gain and −K·T the first moment of
// r/δr(s) = c·(sI − A)⁻¹·b at s → 0, with A written out here from Prestero's linear terms (the
// quadratic ones vanish at v = r = 0), independently of fit_nomoto's numerical Jacobian.
TEST(NomotoModel, MatchesTheLowFrequencyResponseOfTheYawModel) {
  const afsmc::plants::remus100::ReducedYawModel yaw({}, 1.54);
  const afsmc::plants::remus100::NomotoModel n = afsmc::plants::remus100::fit_nomoto(yaw);
  const auto& c = yaw.c;
  const double u0 = yaw.u0;
  Eigen::Matrix2d linear;  // [Y; N] = linear·[v; r]
  linear << c.Yuv * u0, (c.Yur - c.m) * u0, c.Nuv * u0, (c.Nur - c.m * c.xg) * u0;
  const Eigen::Matrix2d A = yaw.inverse_mass * linear;
  const Eigen::Vector2d b = yaw.input_gain();
  const auto G = [&](std::complex<double> s) {
    const Eigen::Matrix2cd M = s * Eigen::Matrix2cd::Identity() - A.cast<std::complex<double>>();
    return (M.inverse() * b.cast<std::complex<double>>())[1];
  };
  EXPECT_NEAR(n.K, G(0.0).real(), 1e-8 * std::abs(n.K));
  const double ds = 1e-4;
  const double slope = ((G(ds) - G(-ds)) / (2.0 * ds)).real();  // dG/ds at 0 = −K·T
  EXPECT_NEAR(-n.K * n.T, slope, 1e-6 * std::abs(slope));
  // REMUS is directionally unstable (T < 0), and +δr turns it to port (K/T < 0).
  EXPECT_LT(n.T, 0.0);
  EXPECT_LT(n.input_gain(), 0.0);
  EXPECT_DOUBLE_EQ(n.drift(0.2), -0.2 / n.T);
}

// Heading: ψ 0 → 30° on the 2-state yaw model with the law designed on its Nomoto reduction (no
// v measured), a constant 1° rudder bias in the plant; the integral makes ψ̃ → 0.
TEST(IntegralSmcHeading, TurnsTheRightWayAndRemovesABias) {
  const afsmc::plants::remus100::ReducedYawModel model({}, 1.54);
  const afsmc::plants::remus100::NomotoModel nomoto = afsmc::plants::remus100::fit_nomoto(model);
  const IntegralSmcParameters p{1.0, 2.0, 0.05, 0.1, true, deg2rad(13.6)};
  IntegralSmcState s;
  afsmc::plants::remus100::ReducedYawModel::State x{0.0, 0.0, 0.0};
  Rk4<afsmc::plants::remus100::ReducedYawModel::State> rk4;
  const double Ts = 0.01, psi_d = deg2rad(30.0), bias = deg2rad(1.0);
  double first_fin = 0, max_r = 0;
  for (int k = 0; k < 9000; ++k) {
    const double fin = afsmc::step(p, s, {afsmc::ssa(psi_d - x[0]), -x[2], 0.0},
                                   {nomoto.drift(x[2]), nomoto.input_gain()}, Ts)
                           .u;
    if (k == 0) first_fin = fin;
    rk4.do_step([&](const auto& y, auto& dy, double) { dy = model.derivative(y, fin + bias); }, x,
                k * Ts, Ts);
    max_r = std::max(max_r, x[2]);
  }
  EXPECT_LT(first_fin, 0.0);  // ψ̃ > 0 → starboard turn → δr < 0 with Prestero's rudder
  EXPECT_GT(max_r, 0.0);
  EXPECT_LT(std::abs(afsmc::ssa(psi_d - x[0])), deg2rad(0.01));
}

// Depth: the outer loop feeding integral SMC in pitch on the reduced pitch model of Eq. (71),
// nominal f5 and g52, with a heave drift the model does not know (ż = −u0·θ + w_b, w_b < 0: a
// buoyant vehicle rises). At rest θ = w_b/u0, which the inner integral tracks exactly, so the
// proportional outer loop needs z̃ = (w_b/u0)/γ; the outer integral removes that offset.
TEST(IntegralSmcDepth, OuterIntegralRemovesTheDepthOffset) {
  const afsmc::plants::remus100::ReducedPitchModel model({}, 1.54);
  const double Ts = 0.01, z_d = 10.0, w_b = -0.05;
  const auto fly = [&](double k_z, double& first_fin, double& min_theta) {
    const afsmc::plants::remus100::DepthLoopParameters outer{-0.3, k_z, deg2rad(20.0)};
    const IntegralSmcParameters inner{2.0, 2.0, 0.05, 0.1, true, deg2rad(13.6)};
    afsmc::plants::remus100::DepthLoopState xo;
    IntegralSmcState xi;
    afsmc::plants::remus100::ReducedPitchModel::State x{0.0, 0.0, 0.0};
    Rk4<afsmc::plants::remus100::ReducedPitchModel::State> rk4;
    for (int k = 0; k < 20000; ++k) {
      const double z_err = z_d - x[0];
      const auto c = afsmc::plants::remus100::pitch_command(outer, xo, z_err);
      const NominalAttitudeDynamics m{model.f5(x[1], x[2]), model.g52()};
      const auto out = afsmc::step(inner, xi, {c.theta_d - x[1], -x[2], 0.0}, m, Ts);
      (void)afsmc::plants::remus100::advance(outer, xo, c, z_err, Ts,
                                             afsmc::saturation_side(out.u_unsaturated, inner.u_max),
                                             afsmc::control_direction(m));
      if (k == 0) first_fin = out.u;
      rk4.do_step(
          [&](const auto& y, auto& dy, double) {
            dy = model.derivative(y, out.u);
            dy[0] += w_b;
          },
          x, k * Ts, Ts);
      min_theta = std::min(min_theta, x[1]);
    }
    return z_d - x[0];
  };
  double first_fin = 0, min_theta = 0;
  const double offset = fly(0.0, first_fin, min_theta);
  EXPECT_GT(first_fin, 0.0);             // nose-down fin first
  EXPECT_LT(min_theta, deg2rad(-10.0));  // down through θ
  EXPECT_NEAR(offset, (w_b / model.u0) / -0.3, 1e-4);
  EXPECT_GT(offset, 0.05);  // the vehicle rests above its depth
  EXPECT_NEAR(fly(0.05, first_fin, min_theta), 0.0, 1e-3);
}

}  // namespace
