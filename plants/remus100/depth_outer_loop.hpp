#pragma once

#include <cmath>
#include <numbers>

#include "afsmc/control/conditional_integrator.hpp"
#include "afsmc/control/pid_channel.hpp"
#include "afsmc/math/switching.hpp"
#include "afsmc/parameter_error.hpp"

namespace afsmc::plants::remus100 {

//! The outer loop of a successive-loop depth autopilot (depth → pitch command → fin; Prestero
//! 2001, thesis ch. 9, Fig. 9-8): from the depth error z̃ = z_d − z (z positive down)
//!   θ_d = clamp(γ·(z̃ + k_z·∫z̃ dt), −θ_max, θ_max).
//! γ < 0: a vehicle above its depth (z̃ > 0) is commanded nose down (θ_d < 0), and ż ≈ −u0·θ
//! takes it down. Prestero's γ = −0.772 rad/m; the integral (k_z > 0) is beyond Prestero and off
//! by default. An inner attitude loop (PID or integral SMC) then tracks θ_d with the fin.
struct DepthLoopParameters {
  double gamma = -0.772;                             //!< γ < 0 [rad/m], Prestero Fig. 9-8
  double integral_gain = 0.0;                        //!< k_z ≥ 0 [1/s]; 0 = no integral
  double theta_max = 20.0 * std::numbers::pi / 180;  //!< |θ_d| ≤ θ_max ∈ (0, π/2) [rad]

  //! Throws ParameterError naming the offending parameter.
  void validate() const {
    require_finite(gamma, "gamma");
    require(gamma < 0.0, "gamma",
            "must be < 0: theta_d = gamma*(z_d - z) must pitch the nose down (theta_d < 0) when "
            "the vehicle is above its depth (z positive down)");
    require_non_negative(integral_gain, "integral_gain");
    require_finite(theta_max, "theta_max");
    require(theta_max > 0.0 && theta_max < std::numbers::pi / 2, "theta_max",
            "must lie in (0, pi/2)");
  }
};

//! The outer loop's integral ∫z̃ dt [m·s] (unclamped: conditional integration alone).
struct DepthLoopState {
  ConditionalIntegrator integral;
};

//! The pitch command of one sample.
struct DepthLoopCommand {
  double theta_d = 0;            //!< θ_d, clamped to ±θ_max [rad]
  double theta_d_unclamped = 0;  //!< γ·(z̃ + k_z·∫z̃) [rad]
};

//! θ_d at the sample from the depth error z̃ [m] and the integral of t_k. A non-finite z̃ gives
//! a NaN θ_d (the inner loop then holds its command). Allocates nothing.
[[nodiscard]] inline DepthLoopCommand pitch_command(const DepthLoopParameters& p,
                                                    const DepthLoopState& x,
                                                    double z_error) noexcept {
  DepthLoopCommand c;
  c.theta_d_unclamped = p.gamma * (z_error + p.integral_gain * x.integral.value);
  c.theta_d = std::isfinite(c.theta_d_unclamped)
                  ? clamp(c.theta_d_unclamped, -p.theta_max, p.theta_max)
                  : std::nan("");
  return c;
}

//! Advances ∫z̃ over Ts [s] by forward Euler after the inner loop has run, with the project's
//! anti-windup (ConditionalIntegrator) by conditional integration: the integral moves θ_d in the
//! direction sgn(γ·z̃); it is frozen when θ_d is already clamped in that direction, or when the
//! inner command is saturated
//! (`fin_saturation` = saturation_side of the inner law) in the direction that raising θ_d
//! pushes the fin, −d_inner (d_inner = the inner loop's control direction: both inner laws move
//! u by −d_inner·Δθ_d). Returns whether the integral advanced. Allocates nothing.
inline bool advance(const DepthLoopParameters& p, DepthLoopState& x, const DepthLoopCommand& c,
                    double z_error, double Ts, int fin_saturation,
                    double inner_direction) noexcept {
  if (!(p.integral_gain > 0.0) || !std::isfinite(z_error) || !std::isfinite(Ts) || !(Ts > 0.0))
    return false;
  const double theta_push = p.gamma * z_error;  // sign of the integral's effect on θ_d
  const bool blocked = clamped_towards(c.theta_d_unclamped, p.theta_max, theta_push) ||
                       pushes_into_saturation(fin_saturation, -inner_direction * theta_push);
  return x.integral.add(Ts * z_error, blocked);
}

}  // namespace afsmc::plants::remus100
