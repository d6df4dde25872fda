#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "afsmc/math/switching.hpp"
#include "afsmc/parameter_error.hpp"

namespace afsmc {

//! Parameters of a sampled PID loop in the standard (ISA) form, on a tracking error e = y_d − y
//! whose rate ė comes from a measured rate (derivative on the measurement, no derivative kick):
//!   u = −d·Kp·(e + Td·ė + (1/Ti)·∫e dt),   saturated to ±u_max,
//! with d = sgn(∂ë/∂u) the control direction, as for AFSMC (docs/design.md §3.2). Prestero's inner
//! pitch loop δs = −Kp·(td·s + 1)·e_θ (thesis ch. 9, Fig. 9-5) is d = +1, Ti = ∞. With
//! Prestero's fin signs (+δs pitches the nose down, +δr turns to port) d = +1 on both REMUS
//! channels: ∂ë/∂δ = −g52 > 0 and −g61 > 0 (docs/baselines.md).
struct PidParameters {
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  double kp = 1.0;         //!< Kp > 0 [unit of u per unit of e]
  double td = 0.0;         //!< derivative time Td ≥ 0 [s]
  double ti = kInf;        //!< integral time Ti > 0 [s]; +∞: no integral action
  double direction = 1.0;  //!< d = sgn(∂ë/∂u), +1 or −1
  double u_max = kInf;     //!< output saturation |u| ≤ u_max > 0 [unit of u]

  [[nodiscard]] bool integrating() const noexcept { return std::isfinite(ti); }

  //! Throws ParameterError naming the offending parameter.
  void validate() const {
    require_positive(kp, "kp");
    require_non_negative(td, "td");
    require(!std::isnan(ti) && ti > 0.0, "ti", "must be > 0 (or +inf: no integral action)");
    require(
        direction == 1.0 || direction == -1.0, "direction",
        "the control direction d = sgn(d2e/du) must be +1 or -1, got " + std::to_string(direction));
    require(!std::isnan(u_max) && u_max > 0.0, "u_max", "must be > 0 (or +inf)");
  }
};

//! The integral ∫e dt and the last command (held when a sample is invalid).
struct PidState {
  double integral = 0;  //!< ∫e dt [unit of e · s]
  double u = 0;         //!< last command [unit of u]
};

//! What one PID step computed.
struct PidOutput {
  double u = 0;              //!< command, saturated to ±u_max
  double u_unsaturated = 0;  //!< −d·Kp·(e + Td·ė + ∫e/Ti)
  bool integrated = false;   //!< the integral advanced (not frozen by the anti-windup)
  bool valid = true;         //!< false: e, ė or Ts not finite (or Ts ≤ 0); command held
};

//! +1 when u_unsaturated lies beyond +u_max, −1 beyond −u_max, 0 within the limits.
[[nodiscard]] constexpr int saturation_side(double u_unsaturated, double u_max) noexcept {
  return u_unsaturated > u_max ? 1 : (u_unsaturated < -u_max ? -1 : 0);
}

//! True when a change of u in the direction `push` (its sign) would drive the command further
//! into the saturation `side` (saturation_side): the conditional-integration anti-windup test.
[[nodiscard]] constexpr bool pushes_into_saturation(int side, double push) noexcept {
  return (side > 0 && push > 0.0) || (side < 0 && push < 0.0);
}

//! One sample at error e and error rate ė (= ẏ_d − ẏ, from the measured rate) over the control
//! period Ts [s]: returns the command for [t_k, t_k + Ts), computed with the integral of t_k,
//! then advances the integral by forward Euler, ∫e += Ts·e — unless the command is saturated and
//! the integral would push it further in (conditional integration, the anti-windup: the
//! integral's contribution −d·(Kp/Ti)·∫e moves u in the direction −d·sgn(e)). Defined behaviour
//! for a non-finite sample or Ts: the last command is held, nothing integrates. Allocates
//! nothing.
inline PidOutput step(const PidParameters& p, PidState& x, double e, double e_rate,
                      double Ts) noexcept {
  PidOutput out;
  if (!std::isfinite(e) || !std::isfinite(e_rate) || !std::isfinite(Ts) || !(Ts > 0.0)) {
    out.u = out.u_unsaturated = x.u;
    out.valid = false;
    return out;
  }
  const double integral_term = p.integrating() ? x.integral / p.ti : 0.0;
  out.u_unsaturated = -p.direction * p.kp * (e + p.td * e_rate + integral_term);
  out.u = clamp(out.u_unsaturated, -p.u_max, p.u_max);
  const int side = saturation_side(out.u_unsaturated, p.u_max);
  out.integrated = p.integrating() && !pushes_into_saturation(side, -p.direction * e);
  if (out.integrated) x.integral += Ts * e;
  x.u = out.u;
  return out;
}

}  // namespace afsmc
