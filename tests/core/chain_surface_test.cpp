// The nonlinear chain surface of Eqs. (15)–(32) (surface/chain_surface.hpp) on the ball and beam:
// its derivative along the model against finite differences, the terms written out by hand, the
// cross term of Eq. (27), and the control direction over the states a run flies.
#include "afsmc/surface/chain_surface.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "afsmc/math/dual.hpp"
#include "plants/ball_beam/ball_beam.hpp"
#include "plants/cart_pole/cart_pole.hpp"

namespace {

using afsmc::BacksteppingForm;
using afsmc::ChainSurface;
using afsmc::ChainSurfaceGains;
using afsmc::Dual;
using afsmc::ReferenceSample;
using afsmc::plants::ball_beam::BallBeam;
using Q = std::array<double, 4>;

TEST(Dual, NestedDualsGiveSecondDerivatives) {
  // f(x) = x·sin x: f' = sin x + x cos x, f'' = 2 cos x − x sin x.
  const double x = 0.7;
  using D2 = Dual<Dual<double>>;
  const D2 xd{Dual<double>{x, 1.0}, Dual<double>{1.0, 0.0}};
  const D2 f = xd * sin(xd);
  EXPECT_NEAR(f.v.v, x * std::sin(x), 1e-15);
  EXPECT_NEAR(f.v.d, std::sin(x) + x * std::cos(x), 1e-15);
  EXPECT_NEAR(f.d.d, 2.0 * std::cos(x) - x * std::sin(x), 1e-14);
  // sinc through 0, and its derivative there (0).
  const Dual<double> z = afsmc::sinc(Dual<double>{0.0, 1.0});
  EXPECT_DOUBLE_EQ(z.v, 1.0);
  EXPECT_DOUBLE_EQ(z.d, 0.0);
}

ChainSurfaceGains gains(BacksteppingForm form) {
  ChainSurfaceGains g;
  g.c = {1.0, 2.0};
  g.k = {4.0};
  g.form = form;
  return g;
}

// One RK4 step of the nominal model with u held.
template <class Model>
Q rk4(const Model& m, const Q& q, double u, double h) {
  const auto f = [&](const Q& y) {
    const Q a = m.drift(y), b = m.input(y);
    Q d;
    for (int i = 0; i < 4; ++i)
      d[i] = a[i] + b[i] * u;
    return d;
  };
  const auto add = [](const Q& y, const Q& d, double k) {
    Q o;
    for (int i = 0; i < 4; ++i)
      o[i] = y[i] + k * d[i];
    return o;
  };
  const Q k1 = f(q), k2 = f(add(q, k1, h / 2)), k3 = f(add(q, k2, h / 2)), k4 = f(add(q, k3, h));
  Q o;
  for (int i = 0; i < 4; ++i)
    o[i] = q[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return o;
}

// The reference's Taylor polynomial advanced by τ (what the surface assumes between samples).
ReferenceSample advanced(const ReferenceSample& r, double tau) {
  return {r.value + tau * (r.rate + 0.5 * r.acceleration * tau), r.rate + r.acceleration * tau,
          r.acceleration};
}

// ṡ = drift + gain·u of Eq. (32) against the central difference of s along the nominal model
// (RK4 over ±h, u held, the reference advanced along its Taylor polynomial), at random states of
// the box ±scale, random references and inputs, both forms.
template <class Model>
void expect_derivative_is_the_finite_difference(const Model& model, const Q& scale, double u_max,
                                                ChainSurfaceGains g) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const BacksteppingForm form : {BacksteppingForm::paper, BacksteppingForm::textbook}) {
    g.form = form;
    const ChainSurface<Model> surface(model, g);
    for (int trial = 0; trial < 200; ++trial) {
      Q q;
      for (int i = 0; i < 4; ++i)
        q[i] = scale[i] * unit(rng);
      const ReferenceSample ref{scale[0] * unit(rng), 0.1 * unit(rng), 0.1 * unit(rng)};
      const double u = u_max * unit(rng);
      const afsmc::ChainSample at = surface.evaluate(q, ref);
      const double h = 1e-4;
      const double s_plus = surface.evaluate(rk4(model, q, u, h), advanced(ref, h)).s;
      const double s_minus = surface.evaluate(rk4(model, q, u, -h), advanced(ref, -h)).s;
      const double fd = (s_plus - s_minus) / (2 * h);
      const double ad = at.drift + at.gain * u;
      EXPECT_NEAR(ad, fd, 1e-6 * (1.0 + std::abs(fd))) << "trial " << trial;
    }
  }
}

TEST(ChainSurface, DerivativeAlongTheModelIsTheFiniteDifference) {
  expect_derivative_is_the_finite_difference(
      BallBeam{afsmc::plants::ball_beam::BallBeamParameters{}}, {0.4, 0.5, 0.4, 1.0}, 2.0,
      gains(BacksteppingForm::paper));
  ChainSurfaceGains cart_pole;
  cart_pole.c = {0.25, 1.0};
  cart_pole.k = {5.0};
  expect_derivative_is_the_finite_difference(
      afsmc::plants::cart_pole::CartPole{afsmc::plants::cart_pole::CartPoleParameters{}},
      {2.0, 1.0, 0.5, 2.0}, 10.0, cart_pole);
}

TEST(ChainSurface, PaperFormIsTheRecursionWrittenOutByHand) {
  // Zero centrifugal term (α̇ = 0 in f₁*'s contribution is not assumed): written out for the
  // ball and beam, rz = rx = 2, paper form, constant reference z_d:
  //   z̃ = z_d − r, z̃' = −ṙ, z̃'' = −B(r α̇² − g sin α) on the design model,
  //   φ₁ = (c₀ z̃ + c₁ z̃')/(B g),  φ̇₁ = (c₀ z̃' + c₁ z̃'')/(B g),
  //   e₁ = −α − φ₁,  φ₂ = φ̇₁ − K₁ e₁,  s = −α̇ − φ₂.
  afsmc::plants::ball_beam::BallBeamParameters p;
  const BallBeam model{p};
  const double B = p.rolling_factor(), g = p.gravity, c0 = 1.0, c1 = 2.0, k1 = 4.0;
  const ChainSurface<BallBeam> surface(model, gains(BacksteppingForm::paper));
  for (const Q q : {Q{0.1, -0.2, 0.05, 0.3}, Q{-0.3, 0.4, -0.2, -0.8}, Q{0.0, 0.0, 0.0, 0.0}}) {
    const double zd = 0.25;
    const double zt = zd - q[0], ztd = -q[1];
    const double ztdd = -B * (q[0] * q[3] * q[3] - g * std::sin(q[2]));
    const double phi1 = (c0 * zt + c1 * ztd) / (B * g);
    const double phi1_dot = (c0 * ztd + c1 * ztdd) / (B * g);
    const double e1 = -q[2] - phi1;
    const double s = -q[3] - (phi1_dot - k1 * e1);
    const afsmc::ChainSample at = surface.evaluate(q, {zd, 0.0, 0.0});
    EXPECT_NEAR(at.s, s, 1e-12);
    EXPECT_NEAR(at.e1, e1, 1e-14);
    EXPECT_NEAR(at.phi1, phi1, 1e-15);
  }
}

TEST(ChainSurface, TextbookFormAddsTheCrossTermOfEquation27) {
  // s_textbook − s_paper = −(∂V₁/∂z̃')·g₁(α), V₁ = ½Z̃ᵀPZ̃, AᵀP + PA = −I for A = [0 1; −c₀ −c₁]:
  // p₁₂ = 1/(2c₀), p₂₂ = (1 + c₀)/(2c₀c₁).
  afsmc::plants::ball_beam::BallBeamParameters p;
  const BallBeam model{p};
  const double c0 = 1.0, c1 = 2.0;
  const ChainSurface<BallBeam> paper(model, gains(BacksteppingForm::paper));
  const ChainSurface<BallBeam> textbook(model, gains(BacksteppingForm::textbook));
  const Q q{0.1, -0.2, 0.3, 0.5};
  const double zd = -0.2;
  const double p12 = 1.0 / (2 * c0), p22 = (1 + c0) / (2 * c0 * c1);
  const double dv1 = p12 * (zd - q[0]) + p22 * -q[1];
  const double g1 = p.rolling_factor() * p.gravity * std::sin(q[2]) / q[2];
  const double difference =
      textbook.evaluate(q, {zd, 0.0, 0.0}).s - paper.evaluate(q, {zd, 0.0, 0.0}).s;
  EXPECT_NEAR(difference, -dv1 * g1, 1e-12);
}

TEST(ChainSurface, ControlDirectionIsConstantOverTheBeam) {
  // d = sgn(∂ṡ/∂τ) = −1: s = −α̇ − φ₂ and τ reaches α̈ with gain 1/(M r² + J + J_b) > 0.
  const BallBeam model{afsmc::plants::ball_beam::BallBeamParameters{}};
  const ChainSurface<BallBeam> surface(model, gains(BacksteppingForm::textbook));
  for (double r = -0.5; r <= 0.5; r += 0.05)
    for (double a = -1.0; a <= 1.0; a += 0.1) {
      const double gain = surface.evaluate({r, 0.3, a, -0.2}, {0.0, 0.0, 0.0}).gain;
      EXPECT_LT(gain, 0.0) << "r " << r << " alpha " << a;
    }
}

TEST(ChainSurface, ControlDirectionOfTheCartPoleHoldsBelowSixtyDegrees) {
  // s = −θ̇ − φ₂ and F reaches θ̈ with −cos θ/(M·l·(4/3 − m_p cos²θ/M)) < 0, but also ẍ, on
  // which φ₂ depends through ẋ with ∂φ₂/∂ẋ = −(c₀ + K₁c₁)/g₁(0) (paper form). d = sgn(∂ṡ/∂F)
  // = +1 while the first term wins: for c = [0.25, 1], K₁ = 5 up to |θ| ≈ 69°; beyond, the sign
  // flips (and with c₀ + K₁c₁ ≳ 14.7 it flips at θ = 0 already: docs/plants.md).
  const afsmc::plants::cart_pole::CartPole model{afsmc::plants::cart_pole::CartPoleParameters{}};
  ChainSurfaceGains g;
  g.c = {0.25, 1.0};
  g.k = {5.0};
  g.form = BacksteppingForm::paper;
  const ChainSurface<afsmc::plants::cart_pole::CartPole> surface(model, g);
  for (double x = -2.4; x <= 2.4; x += 0.4)
    for (double theta = -60.0; theta <= 60.0; theta += 5.0)
      for (double rate : {-2.0, 0.0, 2.0}) {
        const afsmc::plants::cart_pole::CartPole::State q{x, 0.5, afsmc::deg2rad(theta), rate};
        const double gain = surface.evaluate({q[0], q[1], q[2], q[3]}, {1.0, 0.0, 0.0}).gain;
        EXPECT_GT(gain, 0.0) << "x " << x << " theta " << theta << " rate " << rate;
      }
  for (const double theta : {-80.0, 80.0})
    EXPECT_LT(surface.evaluate({0.0, 0.0, afsmc::deg2rad(theta), 0.0}, {1.0, 0.0, 0.0}).gain, 0.0);
  g.k = {15.0};  // c₀ + K₁c₁ = 15.25: the direction flips at the equilibrium itself
  EXPECT_LT(ChainSurface<afsmc::plants::cart_pole::CartPole>(model, g).evaluate({}, {}).gain, 0.0);
}

TEST(ChainSurface, RejectsGainsThatCannotStabilize) {
  const BallBeam model{afsmc::plants::ball_beam::BallBeamParameters{}};
  ChainSurfaceGains g = gains(BacksteppingForm::paper);
  g.c = {-1.0, 2.0};
  EXPECT_THROW(ChainSurface<BallBeam>(model, g), afsmc::ParameterError);
  g.c = {1.0, 2.0};
  g.k = {0.0};
  EXPECT_THROW(ChainSurface<BallBeam>(model, g), afsmc::ParameterError);
}

}  // namespace
