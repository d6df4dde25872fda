// The AFSMC channel law (docs/design.md §3.2, Eqs. (49), (54)–(56)) and its Lyapunov function (57),
// on an error-dynamics plant where everything is known: ṡ = β·(u − b*ᵀw(s) − ξ(t)).
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>

#include "afsmc/control/afsmc_channel.hpp"

namespace {

using afsmc::AfsmcOutput;
using afsmc::AfsmcParameters;
using afsmc::AfsmcState;
using afsmc::GaussianPartition;
using afsmc::RuleVector;

RuleVector vec6(double a, double b, double c, double d, double e, double f) {
  RuleVector v(6);
  v << a, b, c, d, e, f;
  return v;
}

AfsmcParameters paper_parameters(double direction) {
  AfsmcParameters p;
  p.partition = GaussianPartition::evenly_spaced(6, 1.0);
  p.b0 = vec6(-0.5, -0.25, -0.05, 0.05, 0.25, 0.5);  // Section 5.1
  p.alpha1 = 10.0;
  p.alpha2 = 8.0;
  p.kappa0 = 0.0;
  p.direction = direction;
  return p;
}

// The known plant. β = ∂ṡ/∂u; the ideal control is u* = b*ᵀw(s) + ξ(t), |ξ| ≤ κ.
struct ErrorPlant {
  double beta;
  RuleVector b_star = vec6(0.9, 0.6, 0.2, -0.2, -0.6, -0.9);
  double xi_amplitude = 0.3;
  GaussianPartition partition = GaussianPartition::evenly_spaced(6, 1.0);

  [[nodiscard]] double xi(double t) const { return xi_amplitude * std::sin(2.0 * t); }
  [[nodiscard]] double sdot(double s, double u, double t) const {
    return beta * (u - b_star.dot(partition.firing_strengths(s)) - xi(t));
  }
};

// V of Eq. (57) with the signs of docs/design.md §3.2 (κ = sup|ξ|).
double lyapunov(const ErrorPlant& plant, const AfsmcParameters& p, const AfsmcState& x, double s) {
  const double kappa = plant.xi_amplitude;
  const RuleVector b_tilde = plant.b_star - x.b_hat;
  const double k_tilde = kappa - x.kappa_hat;
  const double b = std::abs(plant.beta);
  return 0.5 * s * s + b / (2.0 * p.alpha1) * b_tilde.squaredNorm() +
         b / (2.0 * p.alpha2) * k_tilde * k_tilde;
}

struct LoopResult {
  double s_final = 0;
  double max_excess = -std::numeric_limits<double>::infinity();  // max of ΔV − Δs²
  double max_vdot_error = 0;  // |ΔV/Ts − V̇_analytic| / (|V̇_analytic| + 1e-3), away from s = 0
  double v0 = 0, v_final = 0;
  int compared = 0;
};

LoopResult run_loop(const ErrorPlant& plant, const AfsmcParameters& p, double s0, double duration,
                    double Ts = 1e-4) {
  namespace odeint = boost::numeric::odeint;
  odeint::runge_kutta4<double> rk4;
  AfsmcState x = afsmc::initial_state(p);
  double s = s0, t = 0.0;
  LoopResult res;
  res.v0 = lyapunov(plant, p, x, s);
  const int steps = static_cast<int>(duration / Ts);
  for (int k = 0; k < steps; ++k) {
    const double v_before = lyapunov(plant, p, x, s);
    const double s_before = s;
    const double vdot_before =
        -plant.beta * s * plant.xi(t) - std::abs(plant.beta) * std::abs(s) * plant.xi_amplitude;
    const AfsmcOutput out = afsmc::step(p, x, s, Ts);  // command for [t, t + Ts), adapts B̂, κ̂
    rk4.do_step([&](double y, double& dydt, double tau) { dydt = plant.sdot(y, out.u, tau); }, s, t,
                Ts);
    t += Ts;
    const double v_after = lyapunov(plant, p, x, s);
    res.max_excess =
        std::max(res.max_excess, (v_after - v_before) - (s - s_before) * (s - s_before));
    if (std::abs(s_before) > 0.05 && std::abs(s) > 0.05) {
      const double vdot_after =
          -plant.beta * s * plant.xi(t) - std::abs(plant.beta) * std::abs(s) * plant.xi_amplitude;
      const double analytic = 0.5 * (vdot_before + vdot_after);
      res.max_vdot_error =
          std::max(res.max_vdot_error,
                   std::abs((v_after - v_before) / Ts - analytic) / (std::abs(analytic) + 1e-3));
      ++res.compared;
    }
  }
  res.s_final = s;
  res.v_final = lyapunov(plant, p, x, s);
  return res;
}

class LyapunovSign : public ::testing::TestWithParam<double> {};

TEST_P(LyapunovSign, VIsNonIncreasingAndSConverges) {
  const double beta = GetParam();
  const ErrorPlant plant{beta};
  const AfsmcParameters p = paper_parameters(beta > 0 ? 1.0 : -1.0);
  const LoopResult r = run_loop(plant, p, 1.5, 15.0);
  // Per sampled step V may rise only by the O(Δs²) of the held command around s = 0.
  EXPECT_LE(r.max_excess, 1e-12);
  EXPECT_LT(r.v_final, r.v0);
  EXPECT_LT(std::abs(r.s_final), 5e-3);
  // V̇ = −βsξ − |β||s|κ (docs/design.md §3.2), measured along the loop where s keeps its sign. The
  // sampled law holds s_k over a period, so the terms that cancel exactly in continuous time
  // (β·s·b̃ᵀw from the plant and from Eq. (54)) leave an O(Ts) residue: it must vanish with Ts.
  EXPECT_GT(r.compared, 100);
  EXPECT_LT(r.max_vdot_error, 0.1);
#ifndef AFSMC_SANITIZED_BUILD  // 600 000 steps that check a number, not memory: Release builds only
  const LoopResult fine = run_loop(plant, p, 1.5, 15.0, 2.5e-5);
  EXPECT_LT(fine.max_vdot_error, r.max_vdot_error / 3.0);
  EXPECT_LE(fine.max_excess, 1e-12);
#endif
}

INSTANTIATE_TEST_SUITE_P(BothControlDirections, LyapunovSign, ::testing::Values(2.0, -1.5));

TEST(AfsmcChannel, WrongControlDirectionDiverges) {
  const ErrorPlant plant{2.0};
  const AfsmcParameters wrong = paper_parameters(-1.0);  // d = −1 on a plant with β > 0
  const LoopResult r = run_loop(plant, wrong, 0.5, 5.0);
  EXPECT_GT(std::abs(r.s_final), 10.0);
}

TEST(AfsmcChannel, OneStepIsForwardEulerOfTheLaw) {
  AfsmcParameters p = paper_parameters(1.0);
  p.kappa0 = 0.2;
  AfsmcState x = afsmc::initial_state(p);
  const double s = 0.3, Ts = 0.01;
  const RuleVector w = p.partition.firing_strengths(s);
  const AfsmcOutput out = afsmc::step(p, x, s, Ts);
  EXPECT_DOUBLE_EQ(out.u_fuzzy, p.b0.dot(w));              // Eq. (48) with B̂(t_k)
  EXPECT_DOUBLE_EQ(out.u_switching, -1.0 * 0.2 * 1.0);     // −d·κ̂·sgn(s), Eq. (55)
  EXPECT_DOUBLE_EQ(out.u, out.u_fuzzy + out.u_switching);  // Eq. (49)
  for (int r = 0; r < 6; ++r)
    EXPECT_DOUBLE_EQ(x.b_hat[r], p.b0[r] - 1.0 * p.alpha1 * s * w[r] * Ts);  // Eq. (54)
  EXPECT_DOUBLE_EQ(x.kappa_hat, 0.2 + p.alpha2 * s * Ts);                    // Eq. (56)
  EXPECT_TRUE(out.valid);
  EXPECT_TRUE(out.adapted);
}

TEST(AfsmcChannel, SaturatesTheCommand) {
  AfsmcParameters p = paper_parameters(1.0);
  p.kappa0 = 5.0;
  p.u_max = 0.2;
  AfsmcState x = afsmc::initial_state(p);
  EXPECT_EQ(afsmc::step(p, x, 0.5, 0.01).u, -0.2);
  EXPECT_EQ(afsmc::step(p, x, -0.5, 0.01).u, 0.2);
}

TEST(AfsmcChannel, NonFiniteSampleHoldsTheLastCommandAndDoesNotAdapt) {
  AfsmcParameters p = paper_parameters(1.0);
  p.kappa0 = 0.1;
  AfsmcState x = afsmc::initial_state(p);
  const double u_last = afsmc::step(p, x, 0.4, 0.01).u;
  const AfsmcState before = x;
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    const AfsmcOutput out = afsmc::step(p, x, bad, 0.01);
    EXPECT_FALSE(out.valid);
    EXPECT_EQ(out.u, u_last);
    EXPECT_EQ(x.kappa_hat, before.kappa_hat);
    EXPECT_EQ(x.b_hat, before.b_hat);
  }
  EXPECT_FALSE(afsmc::step(p, x, 0.4, std::nan("")).valid);
  EXPECT_FALSE(afsmc::step(p, x, 0.4, 0.0).valid);
}

TEST(AfsmcRobust, BoundaryLayerReplacesSgnInsideTheLayer) {
  AfsmcParameters p = paper_parameters(1.0);
  p.kappa0 = 0.4;
  p.boundary_layer = 0.1;
  AfsmcState x = afsmc::initial_state(p);
  EXPECT_DOUBLE_EQ(afsmc::step(p, x, 0.05, 0.01).u_switching, -0.4 * 0.5);
  x = afsmc::initial_state(p);
  EXPECT_DOUBLE_EQ(afsmc::step(p, x, -0.3, 0.01).u_switching, 0.4);
}

TEST(AfsmcRobust, DeadZoneStopsAdaptationForSmallS) {
  AfsmcParameters p = paper_parameters(1.0);
  p.dead_zone = 0.05;
  AfsmcState x = afsmc::initial_state(p);
  const AfsmcOutput inside = afsmc::step(p, x, 0.04, 0.01);
  EXPECT_FALSE(inside.adapted);
  EXPECT_EQ(x.b_hat, p.b0);
  EXPECT_EQ(x.kappa_hat, p.kappa0);
  EXPECT_TRUE(afsmc::step(p, x, 0.06, 0.01).adapted);
  EXPECT_GT(x.kappa_hat, p.kappa0);
}

TEST(AfsmcRobust, ProjectionKeepsEstimatesInTheirBounds) {
  AfsmcParameters p = paper_parameters(1.0);
  p.b_min = -0.6;
  p.b_max = 0.6;
  p.kappa_max = 0.3;
  AfsmcState x = afsmc::initial_state(p);
  for (int k = 0; k < 20000; ++k)
    (void)afsmc::step(p, x, k % 2 ? 2.0 : -1.0, 0.01);
  EXPECT_LE(x.b_hat.maxCoeff(), 0.6);
  EXPECT_GE(x.b_hat.minCoeff(), -0.6);
  EXPECT_EQ(x.kappa_hat, 0.3);  // pushed hard into the bound, and held there
  // Without projection the same sequence winds κ̂ far beyond it.
  AfsmcParameters pure = paper_parameters(1.0);
  AfsmcState y = afsmc::initial_state(pure);
  for (int k = 0; k < 20000; ++k)
    (void)afsmc::step(pure, y, k % 2 ? 2.0 : -1.0, 0.01);
  EXPECT_GT(y.kappa_hat, 100.0);
}

TEST(AfsmcRobust, LeakageDecaysEstimatesTowardsTheirInitialValues) {
  AfsmcParameters p = paper_parameters(1.0);
  p.leakage = 0.5;
  p.kappa0 = 0.1;
  AfsmcState x = afsmc::initial_state(p);
  x.b_hat.array() += 1.0;
  x.kappa_hat = 2.1;
  const double Ts = 0.01;
  for (int k = 0; k < 100; ++k)
    (void)afsmc::step(p, x, 0.0, Ts);  // s = 0: only the leakage acts
  const double factor = std::pow(1.0 - 0.5 * Ts, 100);
  for (int r = 0; r < 6; ++r)
    EXPECT_NEAR(x.b_hat[r] - p.b0[r], factor, 1e-12);
  EXPECT_NEAR(x.kappa_hat - p.kappa0, 2.0 * factor, 1e-12);
}

TEST(AfsmcRobust, FreezeOnSaturationIsDirectional) {
  AfsmcParameters p = paper_parameters(1.0);
  p.u_max = 0.1;
  p.freeze_on_saturation = true;
  AfsmcState x = afsmc::initial_state(p);
  x.b_hat.setConstant(1.0);  // u_fuz = 1 > u_max: saturated high
  // s < 0 with d = +1: the laws push u up (−d·s > 0), further into saturation: frozen.
  const AfsmcOutput up = afsmc::step(p, x, -0.5, 0.01);
  EXPECT_FALSE(up.adapted);
  EXPECT_EQ(x.b_hat, RuleVector::Constant(6, 1.0));
  // s > 0: the laws pull u back out of saturation: they run.
  const AfsmcOutput down = afsmc::step(p, x, 0.5, 0.01);
  EXPECT_TRUE(down.adapted);
  EXPECT_LT(x.b_hat.sum(), 6.0);
}

// Slotine & Li: adapting on s_Δ = s − Φ·sat(s/Φ), nothing moves inside the boundary layer and
// outside it the rates are those of the law on s_Δ (κ̂: α2·|s_Δ|).
TEST(AfsmcRobust, AdaptationOnSDeltaStopsInsideTheLayerAndIsContinuousAtItsEdge) {
  AfsmcParameters p = paper_parameters(1.0);
  p.boundary_layer = 0.1;
  p.adapt_on_s_delta = afsmc::SDeltaAdaptation::all;
  const double Ts = 0.01;
  AfsmcState x = afsmc::initial_state(p);
  (void)afsmc::step(p, x, 0.09, Ts);
  EXPECT_EQ(x.b_hat, p.b0);
  EXPECT_EQ(x.kappa_hat, 0.0);
  (void)afsmc::step(p, x, 0.25, Ts);
  EXPECT_NEAR(x.kappa_hat, Ts * p.alpha2 * 0.15, 1e-15);
  const RuleVector w = p.partition.firing_strengths(0.25);
  for (int r = 0; r < 6; ++r)
    EXPECT_NEAR(x.b_hat[r] - p.b0[r], -Ts * p.alpha1 * 0.15 * w[r], 1e-15);
  // Just outside the edge the rate is near zero: no jump (the hard dead zone jumps to α2·ε).
  x = afsmc::initial_state(p);
  (void)afsmc::step(p, x, 0.1 + 1e-9, Ts);
  EXPECT_LT(x.kappa_hat, 1e-9);
  AfsmcParameters hard = paper_parameters(1.0);
  hard.dead_zone = 0.1;
  AfsmcState y = afsmc::initial_state(hard);
  (void)afsmc::step(hard, y, 0.1 + 1e-9, Ts);
  EXPECT_NEAR(y.kappa_hat, Ts * hard.alpha2 * 0.1, 1e-9);
}

// κ̂ on s_Δ only: inside the layer κ̂ stays, B̂ still learns (a steady offset the layer's
// proportional action alone would leave).
TEST(AfsmcRobust, KappaOnlyOnSDeltaKeepsTheSingletonsLearningInsideTheLayer) {
  AfsmcParameters p = paper_parameters(1.0);
  p.boundary_layer = 0.1;
  p.adapt_on_s_delta = afsmc::SDeltaAdaptation::kappa;
  const double Ts = 0.01;
  AfsmcState x = afsmc::initial_state(p);
  (void)afsmc::step(p, x, 0.05, Ts);
  EXPECT_EQ(x.kappa_hat, 0.0);
  const RuleVector w = p.partition.firing_strengths(0.05);
  for (int r = 0; r < 6; ++r)
    EXPECT_NEAR(x.b_hat[r] - p.b0[r], -Ts * p.alpha1 * 0.05 * w[r], 1e-15);
}

TEST(AfsmcRobust, ContinuousDeadZoneAdaptsOnTheExcessOverEpsilon) {
  AfsmcParameters p = paper_parameters(-1.0);
  p.dead_zone = 0.05;
  p.continuous_dead_zone = true;
  const double Ts = 0.01;
  AfsmcState x = afsmc::initial_state(p);
  EXPECT_TRUE(afsmc::step(p, x, -0.04, Ts).adapted);  // no hard cut-off, but e = 0 inside
  EXPECT_EQ(x.kappa_hat, 0.0);
  EXPECT_EQ(x.b_hat, p.b0);
  (void)afsmc::step(p, x, -0.3, Ts);
  EXPECT_NEAR(x.kappa_hat, Ts * p.alpha2 * 0.25, 1e-15);
  const RuleVector w = p.partition.firing_strengths(-0.3);
  for (int r = 0; r < 6; ++r)  // dB̂ = −d·α1·e·w with d = −1, e = −0.25
    EXPECT_NEAR(x.b_hat[r] - p.b0[r], Ts * p.alpha1 * -0.25 * w[r], 1e-15);
}

// Ioannou's switching σ: no leakage while the estimate stays within M0 of its initial value,
// full σ beyond 2·M0, linear between.
TEST(AfsmcRobust, SwitchingSigmaLeaksOnlyFarFromTheInitialValues) {
  AfsmcParameters p = paper_parameters(1.0);
  p.leakage = 0.5;
  p.leakage_bound = 1.0;
  EXPECT_EQ(afsmc::leakage_rate(p, 0.5), 0.0);
  EXPECT_EQ(afsmc::leakage_rate(p, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(afsmc::leakage_rate(p, 1.5), 0.25);
  EXPECT_EQ(afsmc::leakage_rate(p, 3.0), 0.5);
  const double Ts = 0.01;
  AfsmcState x = afsmc::initial_state(p);
  x.kappa_hat = 0.8;  // within M0: s = 0 leaves it alone
  (void)afsmc::step(p, x, 0.0, Ts);
  EXPECT_EQ(x.kappa_hat, 0.8);
  x.kappa_hat = 3.0;  // beyond 2·M0: the fixed σ's decay
  (void)afsmc::step(p, x, 0.0, Ts);
  EXPECT_DOUBLE_EQ(x.kappa_hat, 3.0 - Ts * 0.5 * 3.0);
  p.leakage_bound = 0.0;  // fixed σ: leaks near the initial value too
  x.kappa_hat = 0.8;
  (void)afsmc::step(p, x, 0.0, Ts);
  EXPECT_DOUBLE_EQ(x.kappa_hat, 0.8 - Ts * 0.5 * 0.8);
}

TEST(AfsmcParameters, ValidationNamesTheParameter) {
  const auto expect_bad = [](auto mutate, const std::string& name) {
    AfsmcParameters p = paper_parameters(1.0);
    mutate(p);
    try {
      p.validate();
      ADD_FAILURE() << name << " accepted";
    } catch (const afsmc::ParameterError& e) {
      EXPECT_EQ(e.parameter(), name) << e.what();
    }
  };
  EXPECT_NO_THROW(paper_parameters(1.0).validate());
  expect_bad([](AfsmcParameters& p) { p.alpha1 = 0.0; }, "alpha1");
  expect_bad([](AfsmcParameters& p) { p.alpha2 = -1.0; }, "alpha2");
  expect_bad([](AfsmcParameters& p) { p.alpha1 = std::nan(""); }, "alpha1");
  expect_bad([](AfsmcParameters& p) { p.kappa0 = -0.1; }, "kappa0");
  expect_bad([](AfsmcParameters& p) { p.direction = 0.0; }, "direction");
  expect_bad([](AfsmcParameters& p) { p.u_max = 0.0; }, "u_max");
  expect_bad([](AfsmcParameters& p) { p.boundary_layer = -0.1; }, "boundary_layer");
  expect_bad([](AfsmcParameters& p) { p.dead_zone = std::nan(""); }, "dead_zone");
  expect_bad([](AfsmcParameters& p) { p.leakage = -1.0; }, "leakage");
  expect_bad([](AfsmcParameters& p) { p.leakage_bound = -1.0; }, "leakage_bound");
  expect_bad([](AfsmcParameters& p) { p.adapt_on_s_delta = afsmc::SDeltaAdaptation::kappa; },
             "adapt_on_s_delta");
  expect_bad([](AfsmcParameters& p) { p.b0.resize(5); }, "b0");
  expect_bad([](AfsmcParameters& p) { p.b0[3] = std::nan(""); }, "b0[3]");
  expect_bad([](AfsmcParameters& p) { p.b_max = 0.3; }, "b0[5]");
  expect_bad([](AfsmcParameters& p) { p.partition.widths[1] = -1.0; }, "partition.widths[1]");
  expect_bad([](AfsmcParameters& p) { p.partition = GaussianPartition{}; }, "partition.centres");
  EXPECT_THROW(afsmc::AfsmcChannel(AfsmcParameters{}), afsmc::ParameterError);
}

}  // namespace
