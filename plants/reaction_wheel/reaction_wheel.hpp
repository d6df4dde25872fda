#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "afsmc/math/angle.hpp"
#include "afsmc/math/dual.hpp"
#include "afsmc/parameter_error.hpp"
#include "afsmc/sim/channel_spec.hpp"

namespace afsmc::plants::reaction_wheel {

//! The reaction (inertia) wheel pendulum of Spong, Corke & Lozano, "Nonlinear control of the
//! reaction wheel pendulum", Automatica 37 (2001): a pendulum on a pivot, upright unstable, with a
//! wheel at its end that a motor on the pendulum turns. In the pendulum's angle θ from upright and
//! the wheel's angle q₂ relative to the pendulum (their Eq. (1)):
//!   d₁₁·θ̈ + d₁₂·q̈₂ − m̄·g·sin θ = 0,
//!   d₂₁·θ̈ + d₂₂·q̈₂ = τ − b·q̇₂,
//! d₁₁ = m₁l_c1² + m₂l₁² + I₁ + I₂, d₁₂ = d₂₁ = d₂₂ = I₂, m̄ = m₁l_c1 + m₂l₁; τ the motor's
//! torque, b a bearing friction the nominal model does not know (a model error). The parameters
//! below are a bench-top pendulum of ours (docs/plants.md), not the paper's hardware.
struct ReactionWheelParameters {
  double pendulum_mass = 0.2;        //!< m₁ [kg]
  double pendulum_com = 0.1;         //!< l_c1, pivot to the pendulum's centre of mass [m]
  double pendulum_inertia = 4.5e-4;  //!< I₁ about its centre of mass [kg·m²]
  double wheel_distance = 0.2;       //!< l₁, pivot to the wheel's axle [m]
  double wheel_mass = 0.3;           //!< m₂ [kg]
  double wheel_inertia = 1.5e-3;     //!< I₂ about its axle [kg·m²]
  double gravity = 9.81;             //!< g [m/s²]
  double torque_limit = 0.3;         //!< |τ| ≤ this [N·m]
  double bearing_friction = 0.0;     //!< b [N·m·s/rad]

  void validate() const {
    require_positive(pendulum_mass, "pendulum_mass");
    require_positive(pendulum_com, "pendulum_com");
    require_positive(pendulum_inertia, "pendulum_inertia");
    require_positive(wheel_distance, "wheel_distance");
    require_positive(wheel_mass, "wheel_mass");
    require_positive(wheel_inertia, "wheel_inertia");
    require_positive(gravity, "gravity");
    require(torque_limit > 0.0 && !std::isnan(torque_limit), "torque_limit", "must be > 0");
    require_non_negative(bearing_friction, "bearing_friction");
  }
  //! d₁₁ [kg·m²].
  [[nodiscard]] double d11() const noexcept {
    return pendulum_mass * pendulum_com * pendulum_com +
           wheel_mass * wheel_distance * wheel_distance + pendulum_inertia + wheel_inertia;
  }
  //! m̄ = m₁l_c1 + m₂l₁ [kg·m].
  [[nodiscard]] double mbar() const noexcept {
    return pendulum_mass * pendulum_com + wheel_mass * wheel_distance;
  }

  bool operator==(const ReactionWheelParameters&) const = default;
};

//! The reaction wheel pendulum in the form of Eq. (14). Its total angular momentum about the
//! pivot, h = d₁₁θ̇ + I₂q̇₂, changes only by gravity: ḣ = m̄·g·sin θ, with no torque in it (the
//! motor's torque is internal). So z₁ = h/I₂ = (d₁₁/I₂)·θ̇ + ω (rz = 1; ω = q̇₂ the wheel's speed,
//! z₁ = ω at rest) has ż₁ = (m̄g/I₂)·sin θ exactly, and the design model of Eq. (17) is exact:
//! f₁* = 0, g₁ = −(m̄g/I₂)·sinc θ with x̃₁ = −θ (x₁ = θ, rx = 2). State q = [θ, θ̇, ω]; the wheel's
//! angle is cyclic (nothing depends on it) and not kept.
class ReactionWheel {
 public:
  static constexpr int N = 3, rz = 1, rx = 2;
  using State = Eigen::Matrix<double, N, 1>;
  static constexpr std::array<const char*, N> state_columns{"theta", "theta_dot", "omega"};
  static constexpr std::array<std::array<const char*, 3>, N> state_words{
      {{"pendulum angle from upright", "θ", "rad"},
       {"pendulum rate", "θ̇", "rad/s"},
       {"wheel speed", "ω", "rad/s"}}};
  static constexpr std::array<const char*, 2> input_words{"motor torque", "τ"};

  explicit ReactionWheel(const ReactionWheelParameters& p) : p_(p) { p_.validate(); }

  [[nodiscard]] State dynamics(const State& q, double u) const noexcept {
    const std::array<double, N> a =
        accelerations(std::array<double, N>{q[0], q[1], q[2]}, u, p_.bearing_friction);
    State dq;
    dq << a[0], a[1], a[2];
    return dq;
  }

  //! Its channel's name, which is its scenario table ([wheel]).
  static constexpr std::string_view channel_name = "wheel";

  [[nodiscard]] sim::ChannelSpec channel() const {
    return {std::string(channel_name), "omega", "omega_ref", "torque", "rad/s", false,
            p_.torque_limit,           "N·m"};
  }

  //! The pendulum has fallen past horizontal.
  [[nodiscard]] const char* divergence(const State& q) const noexcept {
    if (std::abs(q[0]) > 0.5 * std::numbers::pi) return "the pendulum has fallen past horizontal";
    return nullptr;
  }

  // The ChainModel of the nominal (frictionless) plant, Eqs. (14), (17).
  template <class T>
  [[nodiscard]] std::array<T, N> coordinates(const std::array<T, N>& q) const {
    return {p_.d11() / p_.wheel_inertia * q[1] + q[2], q[0], q[1]};
  }
  template <class T>
  [[nodiscard]] T f1_star(const std::array<T, N>& /*xi*/) const {
    return T(0.0);
  }
  template <class T>
  [[nodiscard]] T g1(const std::array<T, N>& xi) const {
    return -p_.mbar() * p_.gravity / p_.wheel_inertia * sinc(xi[1]);
  }
  template <class T>
  [[nodiscard]] std::array<T, N> drift(const std::array<T, N>& q) const {
    return accelerations(q, T(0.0), 0.0);
  }
  template <class T>
  [[nodiscard]] std::array<T, N> input(const std::array<T, N>& q) const {
    const std::array<T, N> with = accelerations(q, T(1.0), 0.0), without = drift(q);
    return {T(0.0), with[1] - without[1], with[2] - without[2]};
  }

  [[nodiscard]] const ReactionWheelParameters& parameters() const noexcept { return p_; }

 private:
  //! θ̇, θ̈, ω̇ from Eq. (1) with M = [[d₁₁, I₂], [I₂, I₂]] (det = I₂·(d₁₁ − I₂) > 0).
  template <class T>
  [[nodiscard]] std::array<T, N> accelerations(const std::array<T, N>& q, const T& u,
                                               double b) const {
    using std::sin;
    const double d11 = p_.d11(), i2 = p_.wheel_inertia;
    const T gravity = p_.mbar() * p_.gravity * sin(q[0]);
    const T torque = u - b * q[2];
    const T theta_dd = (gravity - torque) / (d11 - i2);
    const T omega_dd = (d11 * torque - i2 * gravity) / (i2 * (d11 - i2));
    return {q[1], theta_dd, omega_dd};
  }

  ReactionWheelParameters p_;
};

}  // namespace afsmc::plants::reaction_wheel
