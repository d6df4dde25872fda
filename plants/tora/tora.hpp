#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "afsmc/math/angle.hpp"
#include "afsmc/math/dual.hpp"
#include "afsmc/parameter_error.hpp"
#include "afsmc/sim/channel_spec.hpp"

namespace afsmc::plants::tora {

//! TORA, the translational oscillator with a rotational actuator (the benchmark of Bupp,
//! Bernstein & Coppola 1998): a platform on a spring, its oscillation damped only through an
//! eccentric rotor that a torque turns. In the benchmark's normalized coordinates (platform
//! displacement ξ, rotor angle θ, time scaled by the spring's natural frequency, torque u):
//!   ξ̈ + ξ = ε·(θ̇²·sin θ − θ̈·cos θ),
//!   θ̈ = −ε·ξ̈·cos θ + u − b·θ̇,
//! ε the coupling between the two (docs/plants.md), b a rotor friction the nominal model does
//! not know (a model error). Every quantity but θ is non-dimensional (unit "nd").
struct ToraParameters {
  double coupling = 0.1;          //!< ε, 0 < ε < 1
  double rotor_friction = 0.0;    //!< b
  double displacement_limit = 5;  //!< the platform hits its stops beyond ±this
  double torque_limit = 1.0;      //!< |u| ≤ this

  void validate() const {
    require(coupling > 0.0 && coupling < 1.0, "coupling", "must be in (0, 1)");
    require_non_negative(rotor_friction, "rotor_friction");
    require_positive(displacement_limit, "displacement_limit");
    require(torque_limit > 0.0 && !std::isnan(torque_limit), "torque_limit", "must be > 0");
  }

  bool operator==(const ToraParameters&) const = default;
};

//! TORA in the form of Eq. (14), in the coordinates of Jankovic, Fontaine & Kokotović (1996):
//! z₁ = ξ + ε·sin θ (rz = 2) has z̈₁ = −ξ = −z₁ + ε·sin θ exactly, with no torque in it, so the
//! design model of Eq. (17) is exact: f₁* = −z₁, g₁ = −ε·sinc θ with x̃₁ = −θ (x₁ = θ, rx = 2).
//! State q = [ξ, ξ̇, θ, θ̇]; ξ̈, θ̈ solved from the two equations (determinant 1 − ε²cos²θ > 0).
class Tora {
 public:
  static constexpr int N = 4, rz = 2, rx = 2;
  using State = Eigen::Matrix<double, N, 1>;
  static constexpr std::array<const char*, N> state_columns{"xi", "xi_dot", "theta", "theta_dot"};
  static constexpr std::array<std::array<const char*, 3>, N> state_words{
      {{"platform displacement", "ξ", "nd"},
       {"platform speed", "ξ̇", "nd"},
       {"rotor angle", "θ", "rad"},
       {"rotor rate", "θ̇", "nd"}}};
  static constexpr std::array<const char*, 2> input_words{"rotor torque", "u"};

  explicit Tora(const ToraParameters& p) : p_(p) { p_.validate(); }

  [[nodiscard]] State dynamics(const State& q, double u) const noexcept {
    const std::array<double, N> a =
        accelerations(std::array<double, N>{q[0], q[1], q[2], q[3]}, u, p_.rotor_friction);
    State dq;
    dq << a[0], a[1], a[2], a[3];
    return dq;
  }

  //! Its channel's name, which is its scenario table ([platform]).
  static constexpr std::string_view channel_name = "platform";

  [[nodiscard]] sim::ChannelSpec channel() const {
    return {std::string(channel_name), "xi", "xi_ref", "torque", "nd", false,
            p_.torque_limit,           "nd"};
  }

  //! The platform at its stops.
  [[nodiscard]] const char* divergence(const State& q) const noexcept {
    if (std::abs(q[0]) > p_.displacement_limit) return "the platform has hit its stops";
    return nullptr;
  }

  // The ChainModel of the nominal (frictionless) plant, Eqs. (14), (17).
  template <class T>
  [[nodiscard]] std::array<T, N> coordinates(const std::array<T, N>& q) const {
    using std::cos, std::sin;
    const double e = p_.coupling;
    return {q[0] + e * sin(q[2]), q[1] + e * q[3] * cos(q[2]), q[2], q[3]};
  }
  template <class T>
  [[nodiscard]] T f1_star(const std::array<T, N>& xi) const {
    return -xi[0];
  }
  template <class T>
  [[nodiscard]] T g1(const std::array<T, N>& xi) const {
    return -p_.coupling * sinc(xi[2]);
  }
  template <class T>
  [[nodiscard]] std::array<T, N> drift(const std::array<T, N>& q) const {
    return accelerations(q, T(0.0), 0.0);
  }
  template <class T>
  [[nodiscard]] std::array<T, N> input(const std::array<T, N>& q) const {
    const std::array<T, N> with = accelerations(q, T(1.0), 0.0), without = drift(q);
    return {T(0.0), with[1] - without[1], T(0.0), with[3] - without[3]};
  }

  [[nodiscard]] const ToraParameters& parameters() const noexcept { return p_; }

 private:
  template <class T>
  [[nodiscard]] std::array<T, N> accelerations(const std::array<T, N>& q, const T& u,
                                               double b) const {
    using std::cos, std::sin;
    const double e = p_.coupling;
    const T s = sin(q[2]), c = cos(q[2]);
    const T torque = u - b * q[3];
    const T det = 1.0 - e * e * c * c;
    const T xi_dd = (-q[0] + e * q[3] * q[3] * s - e * c * torque) / det;
    const T theta_dd = (e * c * (q[0] - e * q[3] * q[3] * s) + torque) / det;
    return {q[1], xi_dd, q[3], theta_dd};
  }

  ToraParameters p_;
};

}  // namespace afsmc::plants::tora
