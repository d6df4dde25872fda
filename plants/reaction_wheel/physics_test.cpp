// Physics oracles for the reaction wheel pendulum (reaction_wheel.hpp): its dynamics() against
// closed forms written here from the mechanism, independent of the header's code. With θ the
// pendulum's angle from upright, q₂ the wheel's angle relative to the pendulum (ω = q̇₂):
//   T = ½(m₁l_c1² + I₁)θ̇² + ½m₂l₁²θ̇² + ½I₂(θ̇ + ω)²,   V = (m₁l_c1 + m₂l₁)·g·cos θ,
// the motor's torque τ acting between pendulum and wheel (a generalized force on q₂ only), the
// bearing's friction −b·ω with it.
//   1. T + V is conserved with no torque and no friction (a fixed-step RK4 of this file), and the
//      friction dissipates exactly b·ω²;
//   2. the angular momentum about the pivot, h = ∂T/∂θ̇, changes only by gravity: ḣ = m̄g·sin θ,
//      whatever the torque;
//   3. the Euler–Lagrange equations of L = T − V hold for the header's accelerations;
//   4. the Jacobian at the upright equilibrium has the eigenvalues 0 and ±√(m̄g/(d₁₁ − I₂)).
// Oracles 1–4 also reject a copy of the equations with one term wrong (I₂ dropped from d₁₁), so
// that it is shown able to fail.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <random>

#include "plants/reaction_wheel/reaction_wheel.hpp"

namespace {

using afsmc::plants::reaction_wheel::ReactionWheel;
using afsmc::plants::reaction_wheel::ReactionWheelParameters;
using State = ReactionWheel::State;

//! T + V of the mechanism, from its geometry (not from the header's d₁₁ or m̄).
double energy(const ReactionWheelParameters& p, const State& q) {
  const double theta = q[0], theta_dot = q[1], omega = q[2];
  const double pendulum = p.pendulum_mass * p.pendulum_com * p.pendulum_com + p.pendulum_inertia;
  const double wheel_carried = p.wheel_mass * p.wheel_distance * p.wheel_distance;
  const double kinetic = 0.5 * (pendulum + wheel_carried) * theta_dot * theta_dot +
                         0.5 * p.wheel_inertia * (theta_dot + omega) * (theta_dot + omega);
  const double potential = (p.pendulum_mass * p.pendulum_com + p.wheel_mass * p.wheel_distance) *
                           p.gravity * std::cos(theta);
  return kinetic + potential;
}

//! h = ∂T/∂θ̇, from the geometry.
double momentum(const ReactionWheelParameters& p, const State& q) {
  const double pendulum = p.pendulum_mass * p.pendulum_com * p.pendulum_com + p.pendulum_inertia;
  const double wheel_carried = p.wheel_mass * p.wheel_distance * p.wheel_distance;
  return (pendulum + wheel_carried) * q[1] + p.wheel_inertia * (q[1] + q[2]);
}

//! The header's dynamics, or a mutant: I₂ dropped from d₁₁ (the wheel's own inertia forgotten
//! in the pendulum's equation).
struct Model {
  ReactionWheelParameters p;
  bool mutant = false;
  [[nodiscard]] State dynamics(const State& q, double tau) const {
    if (!mutant) return ReactionWheel(p).dynamics(q, tau);
    const double d11 = p.pendulum_mass * p.pendulum_com * p.pendulum_com +
                       p.wheel_mass * p.wheel_distance * p.wheel_distance + p.pendulum_inertia;
    const double i2 = p.wheel_inertia, g = p.mbar() * p.gravity * std::sin(q[0]);
    const double torque = tau - p.bearing_friction * q[2];
    State dq;
    dq << q[1], (g - torque) / (d11 - i2), (d11 * torque - i2 * g) / (i2 * (d11 - i2));
    return dq;
  }
};

State rk4(const Model& m, const State& q, double tau, double h) {
  const State k1 = m.dynamics(q, tau), k2 = m.dynamics(q + 0.5 * h * k1, tau),
              k3 = m.dynamics(q + 0.5 * h * k2, tau), k4 = m.dynamics(q + h * k3, tau);
  return q + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

//! The largest |ΔE| / E₀ over 2 s of free motion from 60° with the wheel spinning.
double energy_drift(const Model& m) {
  State q;
  q << 1.0, -0.5, 20.0;
  const double e0 = energy(m.p, q);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    q = rk4(m, q, 0.0, 1e-3);
    worst = std::max(worst, std::abs(energy(m.p, q) - e0) / std::abs(e0));
  }
  return worst;
}

TEST(ReactionWheelPhysics, EnergyIsConservedWithoutTorqueOrFriction) {
  const Model m{ReactionWheelParameters{}};
  EXPECT_LT(energy_drift(m), 1e-10);
  EXPECT_GT(energy_drift({ReactionWheelParameters{}, true}), 1e-4);
}

TEST(ReactionWheelPhysics, FrictionDissipatesItsPowerAndTheMotorDoesItsWork) {
  ReactionWheelParameters p;
  p.bearing_friction = 2e-4;
  State q;
  q << 0.3, 0.2, 15.0;
  const double tau = 0.05;
  // dE/dt = (τ − b·ω)·ω: the torque's power on the relative coordinate, less the friction's.
  const State dq = ReactionWheel(p).dynamics(q, tau);
  constexpr double eps = 1e-6;
  const double rate = (energy(p, q + eps * dq) - energy(p, q - eps * dq)) / (2.0 * eps);
  EXPECT_NEAR(rate, (tau - p.bearing_friction * q[2]) * q[2], 1e-8);
}

TEST(ReactionWheelPhysics, OnlyGravityChangesTheMomentumAboutThePivot) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.4, 1.4), rate(-3.0, 3.0), speed(-50.0, 50.0),
      torque(-0.3, 0.3);
  ReactionWheelParameters p;
  p.bearing_friction = 1e-3;  // internal too: it does not change h
  for (const bool mutant : {false, true}) {
    double worst = 0.0;
    for (int i = 0; i < 200; ++i) {
      State q;
      q << angle(rng), rate(rng), speed(rng);
      const State dq = Model{p, mutant}.dynamics(q, torque(rng));
      constexpr double eps = 1e-6;
      const double h_dot = (momentum(p, q + eps * dq) - momentum(p, q - eps * dq)) / (2.0 * eps);
      worst = std::max(worst, std::abs(h_dot - p.mbar() * p.gravity * std::sin(q[0])));
    }
    if (mutant)
      EXPECT_GT(worst, 1e-3);
    else
      EXPECT_LT(worst, 1e-9);
  }
}

TEST(ReactionWheelPhysics, EulerLagrangeEquationsHold) {
  // L = T − V with T, V above: ∂L/∂θ̇ = a·θ̇ + I₂(θ̇ + ω), ∂L/∂ω = I₂(θ̇ + ω), ∂L/∂θ = m̄g·sin θ,
  // a = m₁l_c1² + I₁ + m₂l₁². So (a + I₂)·θ̈ + I₂·ω̇ − m̄g·sin θ = 0 and I₂(θ̈ + ω̇) = τ − b·ω.
  ReactionWheelParameters p;
  p.bearing_friction = 5e-4;
  const double a = p.pendulum_mass * p.pendulum_com * p.pendulum_com + p.pendulum_inertia +
                   p.wheel_mass * p.wheel_distance * p.wheel_distance;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-1.4, 1.4), rate(-3.0, 3.0), speed(-50.0, 50.0),
      torque(-0.3, 0.3);
  for (const bool mutant : {false, true}) {
    double worst = 0.0;
    for (int i = 0; i < 200; ++i) {
      State q;
      q << angle(rng), rate(rng), speed(rng);
      const double tau = torque(rng);
      const State dq = Model{p, mutant}.dynamics(q, tau);
      const double pendulum = (a + p.wheel_inertia) * dq[1] + p.wheel_inertia * dq[2] -
                              p.mbar() * p.gravity * std::sin(q[0]);
      const double wheel = p.wheel_inertia * (dq[1] + dq[2]) - (tau - p.bearing_friction * q[2]);
      worst = std::max({worst, std::abs(pendulum), std::abs(wheel)});
    }
    if (mutant)
      EXPECT_GT(worst, 1e-4);
    else
      EXPECT_LT(worst, 1e-12);
  }
}

TEST(ReactionWheelPhysics, UprightLinearizationHasTheTextbookEigenvalues) {
  const ReactionWheelParameters p;
  const double a = p.pendulum_mass * p.pendulum_com * p.pendulum_com + p.pendulum_inertia +
                   p.wheel_mass * p.wheel_distance * p.wheel_distance;
  // θ̈ = m̄g·θ/a at τ = 0 near upright (d₁₁ − I₂ = a): eigenvalues ±√(m̄g/a) and 0 (ω is free).
  const double lambda = std::sqrt(p.mbar() * p.gravity / a);
  for (const bool mutant : {false, true}) {
    const Model m{p, mutant};
    Eigen::Matrix3d jacobian;
    constexpr double eps = 1e-7;
    for (int j = 0; j < 3; ++j) {
      State plus = State::Zero(), minus = State::Zero();
      plus[j] = eps;
      minus[j] = -eps;
      jacobian.col(j) = (m.dynamics(plus, 0.0) - m.dynamics(minus, 0.0)) / (2.0 * eps);
    }
    Eigen::Vector3d real = jacobian.eigenvalues().real();
    std::sort(real.data(), real.data() + 3);
    const bool matches = std::abs(real[0] + lambda) < 1e-6 && std::abs(real[1]) < 1e-6 &&
                         std::abs(real[2] - lambda) < 1e-6;
    EXPECT_EQ(matches, !mutant) << real.transpose() << " vs ±" << lambda;
  }
  EXPECT_NEAR(lambda, 7.37, 0.01);  // the pole docs/plants.md quotes
}

}  // namespace
