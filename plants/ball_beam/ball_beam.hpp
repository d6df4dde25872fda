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

namespace afsmc::plants::ball_beam {

//! The ball and beam with a torque on the beam (Hauser, Sastry & Kokotović 1992, IEEE TAC 37(3),
//! 392–398): a ball of mass M, radius R and inertia J_b rolls without slipping on a beam of
//! inertia J turned by the torque τ. With r the ball's position along the beam (from the pivot)
//! and α the beam's angle (positive: the ball rolls toward −r),
//!   (J_b/R² + M)·r̈ + M·g·sin α − M·r·α̇² = 0,
//!   (M·r² + J + J_b)·α̈ + 2·M·r·ṙ·α̇ + M·g·r·cos α = τ − b·α̇,
//! Hauser's model: the ball's rotational inertia and the centrifugal term r·α̇² kept, the coupling
//! of the ball's spin with the beam's rate (a term −J_b·ṙ·α̇/R of the exact rolling Lagrangian)
//! and the ball's height above the beam's axis left out, as in the source
//! (tests/plant/chain_physics_test.cpp derives both). b is a viscous friction at the pivot that
//! the nominal model leaves out (a model error).
struct BallBeamParameters {
  double ball_mass = 0.05;      //!< M [kg]
  double ball_radius = 0.01;    //!< R [m]
  double ball_inertia = 2e-6;   //!< J_b [kg·m²] (0.4·M·R²: a solid ball)
  double beam_inertia = 0.02;   //!< J [kg·m²]
  double gravity = 9.81;        //!< g [m/s²]
  double pivot_friction = 0.0;  //!< b [N·m·s/rad]
  double beam_length = 1.0;     //!< the ball leaves the beam beyond ±length/2 [m]
  double torque_limit = 2.2;    //!< |τ| ≤ this [N·m]

  void validate() const {
    require_positive(ball_mass, "ball_mass");
    require_positive(ball_radius, "ball_radius");
    require_positive(ball_inertia, "ball_inertia");
    require_positive(beam_inertia, "beam_inertia");
    require_positive(gravity, "gravity");
    require_non_negative(pivot_friction, "pivot_friction");
    require_positive(beam_length, "beam_length");
    require(torque_limit > 0.0 && !std::isnan(torque_limit), "torque_limit", "must be > 0");
  }

  bool operator==(const BallBeamParameters&) const = default;

  //! B = M / (M + J_b/R²): r̈ = B·(r·α̇² − g·sin α).
  [[nodiscard]] double rolling_factor() const noexcept {
    return ball_mass / (ball_mass + ball_inertia / (ball_radius * ball_radius));
  }
};

//! The ball and beam in the form of Eq. (14): z₁ = r (rz = 2), not reached by τ, driven
//! through x₁ = α (rx = 2), which τ drives. State q = ξ = [r, ṙ, α, α̇]; the model is templated
//! on the scalar for the surface builder's duals. The design model of Eq. (17): r̈ = f₁* + g₁·x̃₁
//! with x̃₁ = −α, f₁* = B·r·α̇², g₁ = B·g·sinc(α) (exact: no term dropped).
class BallBeam {
 public:
  static constexpr int N = 4, rz = 2, rx = 2;
  using State = Eigen::Matrix<double, N, 1>;
  static constexpr std::array<const char*, N> state_columns{"r", "r_dot", "alpha", "alpha_dot"};
  //! The state's columns in words (sim::ColumnInfo): words, symbol, unit.
  static constexpr std::array<std::array<const char*, 3>, N> state_words{
      {{"ball position", "r", "m"},
       {"ball speed", "ṙ", "m/s"},
       {"beam angle", "α", "rad"},
       {"beam rate", "α̇", "rad/s"}}};
  static constexpr std::array<const char*, 2> input_words{"beam torque", "τ"};

  explicit BallBeam(const BallBeamParameters& p) : p_(p), b_(p.rolling_factor()) { p_.validate(); }

  //! q̇ of the model (true: with the pivot friction).
  [[nodiscard]] State dynamics(const State& q, double tau) const noexcept {
    const std::array<double, N> a{q[0], q[1], q[2], q[3]};
    const std::array<double, N> f = drift(a), g = input(a);
    State dq;
    for (int i = 0; i < N; ++i)
      dq[i] = f[i] + g[i] * tau;
    dq[3] -= p_.pivot_friction * q[3] / inertia(q[0]);
    return dq;
  }

  //! Its channel's name, which is its scenario table ([position]).
  static constexpr std::string_view channel_name = "position";

  //! The channel the loop measures: the ball's position by the beam's torque.
  [[nodiscard]] sim::ChannelSpec channel() const {
    return {std::string(channel_name), "r", "r_ref", "tau", "m", false, p_.torque_limit, "N·m"};
  }

  //! The ball off the beam, or the beam beyond ±80°.
  [[nodiscard]] const char* divergence(const State& q) const noexcept {
    if (std::abs(q[0]) > 0.5 * p_.beam_length) return "the ball has left the beam";
    if (std::abs(q[2]) > deg2rad(80.0)) return "|beam angle| exceeds 80 deg";
    return nullptr;
  }

  // The ChainModel of the nominal plant (no friction), Eqs. (14), (17).
  template <class T>
  [[nodiscard]] std::array<T, N> coordinates(const std::array<T, N>& q) const {
    return q;
  }
  template <class T>
  [[nodiscard]] T f1_star(const std::array<T, N>& xi) const {
    return b_ * xi[0] * xi[3] * xi[3];
  }
  template <class T>
  [[nodiscard]] T g1(const std::array<T, N>& xi) const {
    return b_ * p_.gravity * sinc(xi[2]);
  }
  template <class T>
  [[nodiscard]] std::array<T, N> drift(const std::array<T, N>& q) const {
    using std::cos, std::sin;
    const T m = p_.ball_mass;
    return {q[1], b_ * (q[0] * q[3] * q[3] - p_.gravity * sin(q[2])), q[3],
            -(m * (2.0 * q[0] * q[1] * q[3] + p_.gravity * q[0] * cos(q[2]))) / inertia(q[0])};
  }
  template <class T>
  [[nodiscard]] std::array<T, N> input(const std::array<T, N>& q) const {
    return {T(0.0), T(0.0), T(0.0), 1.0 / inertia(q[0])};
  }

  [[nodiscard]] const BallBeamParameters& parameters() const noexcept { return p_; }

 private:
  // M·r² + J + J_b.
  template <class T>
  [[nodiscard]] T inertia(const T& r) const {
    return p_.ball_mass * r * r + (p_.beam_inertia + p_.ball_inertia);
  }

  BallBeamParameters p_;
  double b_;
};

}  // namespace afsmc::plants::ball_beam
