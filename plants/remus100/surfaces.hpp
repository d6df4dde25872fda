#pragma once

#include <array>

#include "afsmc/math/angle.hpp"
#include "afsmc/surface/backstepping_surface.hpp"

namespace afsmc::plants::remus100 {

//! REMUS depth (pitch) surface, Eq. (80): s_p = q̃ + (k2 + k1·u0)·θ̃ − k1·k2·z̃, over the error
//! vector [z̃, θ̃, q̃] (pitch_errors). Built by the backstepping recursion on the reduced model
//! Eq. (71) (ż = −u0·θ, θ̇ = q: links a = [−u0, 1]) with gains k1, k2 > 0, u0 > 0 [m/s].
[[nodiscard]] inline LinearSurface pitch_surface(double k1, double k2, double u0) {
  require_positive(u0, "u0");
  const std::array<double, 2> links{-u0, 1.0};
  const std::array<double, 2> gains{k1, k2};
  return backstepping_surface(links, gains, BacksteppingForm::paper);
}

//! Error vector [z̃, θ̃, q̃] of Eq. (72): z̃ = z_d − z [m], θ̃ = θ_d − θ, q̃ = q_d − q [rad, rad/s].
[[nodiscard]] inline ErrorVector pitch_errors(double z_d, double z, double theta_d, double theta,
                                              double q_d, double q) {
  ErrorVector e(3);
  e << z_d - z, theta_d - theta, q_d - q;
  return e;
}

//! REMUS heading (yaw) surface, Eq. (86): s_y = λ·ψ̃ + r̃ over [ψ̃, r̃] (yaw_errors), λ > 0 [1/s].
//! The chain ψ̃' = r̃ (a = [1]) with k_1 = λ.
[[nodiscard]] inline LinearSurface yaw_surface(double lambda) {
  const std::array<double, 1> links{1.0};
  const std::array<double, 1> gains{lambda};
  return backstepping_surface(links, gains, BacksteppingForm::paper);
}

//! Error vector [ψ̃, r̃]: ψ̃ = ssa(ψ_d − ψ) (smallest signed angle), r̃ = r_d − r [rad, rad/s].
[[nodiscard]] inline ErrorVector yaw_errors(double psi_d, double psi, double r_d, double r) {
  ErrorVector e(2);
  e << ssa(psi_d - psi), r_d - r;
  return e;
}

}  // namespace afsmc::plants::remus100
