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

namespace afsmc::plants::cart_pole {

//! The cart–pole: a uniform pole of mass m_p and half-length l hinged on a cart of mass m_c that
//! a horizontal force F drives along a track (Barto, Sutton & Anderson 1983; the frictionless
//! equations as Florian 2007 corrects them, the form of openai/gym's cartpole.py). θ is the
//! pole's angle from upright, positive when it leans toward +x; with M = m_c + m_p,
//!   θ̈ = (g·sin θ − cos θ·(F + m_p·l·θ̇²·sin θ − μ_c·ẋ)/M) / (l·(4/3 − m_p·cos²θ/M)) − μ_p·θ̇/(…),
//!   ẍ = (F + m_p·l·(θ̇²·sin θ − θ̈·cos θ) − μ_c·ẋ) / M.
//! μ_c (a viscous cart friction [N·s/m]) and μ_p (a pivot friction [N·m·s/rad], divided by the
//! pole's inertia about the pivot (4/3)·m_p·l²) are the model errors: the nominal model has none.
struct CartPoleParameters {
  double cart_mass = 1.0;          //!< m_c [kg]
  double pole_mass = 0.1;          //!< m_p [kg]
  double pole_half_length = 0.5;   //!< l [m]
  double gravity = 9.8;            //!< g [m/s²]
  double cart_friction = 0.0;      //!< μ_c [N·s/m]
  double pivot_friction = 0.0;     //!< μ_p [N·m·s/rad]
  double track_half_length = 2.4;  //!< the cart leaves the track beyond ±this [m]
  double force_limit = 10.0;       //!< |F| ≤ this [N]

  void validate() const {
    require_positive(cart_mass, "cart_mass");
    require_positive(pole_mass, "pole_mass");
    require_positive(pole_half_length, "pole_half_length");
    require_positive(gravity, "gravity");
    require_non_negative(cart_friction, "cart_friction");
    require_non_negative(pivot_friction, "pivot_friction");
    require_positive(track_half_length, "track_half_length");
    require(force_limit > 0.0 && !std::isnan(force_limit), "force_limit", "must be > 0");
  }

  bool operator==(const CartPoleParameters&) const = default;
};

//! The cart–pole in the form of Eq. (14): z₁ = x, the cart's position (rz = 2), driven through
//! x₁ = θ (rx = 2), which the force drives. State q = ξ = [x, ẋ, θ, θ̇]. The design model of
//! Eq. (17) is the cart's acceleration that holds the pole at a constant lean (θ̈ = 0 in the pole's
//! equation): ẍ = g·tan θ, so f₁* = 0 and g₁ = −g·tan θ/θ with x̃₁ = −θ (g₁(0) = −g). The force
//! enters ẍ directly too: the surface is built on the design model, its derivative (Eq. (32)) on
//! the whole nominal model.
class CartPole {
 public:
  static constexpr int N = 4, rz = 2, rx = 2;
  using State = Eigen::Matrix<double, N, 1>;
  static constexpr std::array<const char*, N> state_columns{"x", "x_dot", "theta", "theta_dot"};
  static constexpr std::array<std::array<const char*, 3>, N> state_words{
      {{"cart position", "x", "m"},
       {"cart speed", "ẋ", "m/s"},
       {"pole angle from upright", "θ", "rad"},
       {"pole rate", "θ̇", "rad/s"}}};
  static constexpr std::array<const char*, 2> input_words{"force on the cart", "F"};

  explicit CartPole(const CartPoleParameters& p) : p_(p) { p_.validate(); }

  [[nodiscard]] State dynamics(const State& q, double force) const noexcept {
    const std::array<double, N> a = accelerations(std::array<double, N>{q[0], q[1], q[2], q[3]},
                                                  force, p_.cart_friction, p_.pivot_friction);
    State dq;
    dq << a[0], a[1], a[2], a[3];
    return dq;
  }

  //! Its channel's name, which is its scenario table ([cart]).
  static constexpr std::string_view channel_name = "cart";

  [[nodiscard]] sim::ChannelSpec channel() const {
    return {std::string(channel_name), "x", "x_ref", "force", "m", false, p_.force_limit, "N"};
  }

  //! The cart off the track, or the pole fallen beyond ±90°.
  [[nodiscard]] const char* divergence(const State& q) const noexcept {
    if (std::abs(q[0]) > p_.track_half_length) return "the cart has left the track";
    if (std::abs(q[2]) > deg2rad(90.0)) return "the pole has fallen (|theta| > 90 deg)";
    return nullptr;
  }

  // The ChainModel of the nominal (frictionless) plant, Eqs. (14), (17).
  template <class T>
  [[nodiscard]] std::array<T, N> coordinates(const std::array<T, N>& q) const {
    return q;
  }
  template <class T>
  [[nodiscard]] T f1_star(const std::array<T, N>& /*xi*/) const {
    return T(0.0);
  }
  template <class T>
  [[nodiscard]] T g1(const std::array<T, N>& xi) const {
    using std::cos;
    return -p_.gravity * sinc(xi[2]) / cos(xi[2]);  // −g·tan θ/θ
  }
  template <class T>
  [[nodiscard]] std::array<T, N> drift(const std::array<T, N>& q) const {
    return accelerations(q, T(0.0), 0.0, 0.0);
  }
  template <class T>
  [[nodiscard]] std::array<T, N> input(const std::array<T, N>& q) const {
    const std::array<T, N> with = accelerations(q, T(1.0), 0.0, 0.0), without = drift(q);
    return {T(0.0), with[1] - without[1], T(0.0), with[3] - without[3]};
  }

  [[nodiscard]] const CartPoleParameters& parameters() const noexcept { return p_; }

 private:
  // q̇ with the force F and the frictions μ_c, μ_p.
  template <class T>
  [[nodiscard]] std::array<T, N> accelerations(const std::array<T, N>& q, const T& force,
                                               double mu_c, double mu_p) const {
    using std::cos, std::sin;
    const double mp = p_.pole_mass, l = p_.pole_half_length, total = p_.cart_mass + p_.pole_mass;
    const T s = sin(q[2]), c = cos(q[2]);
    const T temp = (force + mp * l * q[3] * q[3] * s - mu_c * q[1]) / total;
    const T denominator = l * (4.0 / 3.0 - mp * c * c / total);
    const T theta_dd =
        (p_.gravity * s - c * temp) / denominator - mu_p * q[3] / ((4.0 / 3.0) * mp * l * l);
    const T x_dd = temp - mp * l * theta_dd * c / total;
    return {q[1], x_dd, q[3], theta_dd};
  }

  CartPoleParameters p_;
};

}  // namespace afsmc::plants::cart_pole
