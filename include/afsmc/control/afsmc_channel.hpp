#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "afsmc/fuzzy/gaussian_partition.hpp"
#include "afsmc/fuzzy/singleton_fuzzy_system.hpp"
#include "afsmc/math/switching.hpp"

namespace afsmc {

//! Which estimates adapt on s_Δ = s − Φ·sat(s/Φ) rather than on s.
enum class SDeltaAdaptation {
  none,   //!< both on s (the paper)
  kappa,  //!< κ̂ on s_Δ (no wind-up inside the layer), B̂ on s (still learns a steady offset)
  all,    //!< κ̂ and B̂ on s_Δ (Slotine & Li)
};

//! Parameters of one adaptive fuzzy sliding mode channel, Eqs. (40)–(56) with the signs of
//! docs/design.md §3.2: with d = sgn(∂ṡ/∂u),
//!   u       = b̂ᵀw(s) − d·κ̂·sgn(s)          (49), (55)
//!   dB̂/dt   = −d·α1·s·w(s)                  (54)  (the printed "α1 W(S)" lacks the factor s)
//!   dκ̂/dt   = α2·|s|                        (56)
//! which make V = ½s² + |β|/(2α1)·b̃ᵀb̃ + |β|/(2α2)·κ̃² (Eq. (57), β = ∂ṡ/∂u) non-increasing.
//! The robust modifications of docs/design.md §3.3 are all off by default (the pure law as
//! printed).
//! The rates, initial gain, control direction and robust modifications of the AFSMC law: what a
//! scenario states of it as it is (laws/afsmc_law.hpp's AfsmcConfig is one, with its fuzzy sets
//! in words), declared once.
struct AfsmcGains {
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  double alpha1 = 10.0;    //!< α1 > 0: singleton adaptation rate, Eq. (54)
  double alpha2 = 8.0;     //!< α2 > 0: switching-gain adaptation rate, Eq. (56)
  double kappa0 = 0.0;     //!< κ̂(0) ≥ 0 [unit of u]
  double direction = 1.0;  //!< d = sgn(∂ṡ/∂u), +1 or −1 (from the nominal model's sign)

  // Robust modifications, docs/design.md §3.3 (each off at its default).
  double boundary_layer = 0.0;  //!< Φ ≥ 0: sat(s/Φ) replaces sgn(s) in Eq. (55); 0 = sgn
  double dead_zone = 0.0;       //!< ε ≥ 0: no adaptation while |s| < ε
  double b_min = -kInf;         //!< projection: b̂ kept in [b_min, b_max] [unit of u]
  double b_max = kInf;          //!< projection upper bound [unit of u]
  double kappa_max = kInf;      //!< projection: κ̂ kept in [0, κ_max] [unit of u]
  double leakage = 0.0;         //!< σ ≥ 0 [1/s]: σ-modification towards B̂(0) and κ̂(0)
  //! M0 ≥ 0: 0 = the fixed σ above; > 0 = Ioannou's switching σ: no leakage while the estimate
  //! lies within M0 of its initial value (‖B̂ − B̂(0)‖, |κ̂ − κ̂(0)|), full σ beyond 2·M0, linear
  //! in between [unit of u]
  double leakage_bound = 0.0;
  bool freeze_on_saturation = false;  //!< no adaptation that pushes u further into saturation
  //! Adapt on s_Δ = s − Φ·sat(s/Φ) (Slotine & Li) instead of s, so that nothing adapts inside
  //! the boundary layer (continuously; needs Φ = boundary_layer > 0): κ̂ only, or κ̂ and B̂
  SDeltaAdaptation adapt_on_s_delta = SDeltaAdaptation::none;
  //! The dead zone ε continuous: adapt on s − ε·sat(s/ε) (zero inside, no jump at its edge)
  //! instead of the hard cut-off "no adaptation while |s| < ε"
  bool continuous_dead_zone = false;

  bool operator==(const AfsmcGains&) const = default;
};

//! The AFSMC law's parameters: its gains, the fuzzy sets on s and B̂(0), the output limit.
struct AfsmcParameters : AfsmcGains {
  GaussianPartition partition;  //!< the fuzzy sets A^r on s, Eq. (40)
  RuleVector b0;                //!< B̂(0): initial singletons [unit of u]
  double u_max = kInf;          //!< output saturation |u| ≤ u_max > 0 [unit of u]

  [[nodiscard]] int rules() const noexcept { return partition.size(); }

  //! Throws ParameterError naming the offending parameter.
  void validate() const {
    partition.validate();
    require(b0.size() == partition.centres.size(), "b0",
            "needs one initial singleton per rule: " + std::to_string(b0.size()) + " for " +
                std::to_string(partition.size()) + " rules");
    require_positive(alpha1, "alpha1");
    require_positive(alpha2, "alpha2");
    require_non_negative(kappa0, "kappa0");
    require(
        direction == 1.0 || direction == -1.0, "direction",
        "the control direction d = sgn(ds/du) must be +1 or -1, got " + std::to_string(direction));
    require(!std::isnan(u_max) && u_max > 0.0, "u_max", "must be > 0 (or +inf)");
    require_non_negative(boundary_layer, "boundary_layer");
    require_non_negative(dead_zone, "dead_zone");
    require(!std::isnan(b_min) && !std::isnan(b_max) && b_min <= b_max, "b_min",
            "projection bounds need b_min <= b_max");
    require(!std::isnan(kappa_max) && kappa_max >= kappa0, "kappa_max",
            "projection bound needs kappa_max >= kappa0");
    require_non_negative(leakage, "leakage");
    require_non_negative(leakage_bound, "leakage_bound");
    require(adapt_on_s_delta == SDeltaAdaptation::none || boundary_layer > 0.0, "adapt_on_s_delta",
            "needs a boundary layer (boundary_layer > 0): s_delta = s - Phi*sat(s/Phi)");
    for (int r = 0; r < b0.size(); ++r) {
      const std::string name = "b0[" + std::to_string(r) + "]";
      require_finite(b0[r], name);
      require(b0[r] >= b_min && b0[r] <= b_max, name, "lies outside [b_min, b_max]");
    }
  }
};

//! The adaptive state of a channel: the estimates B̂ and κ̂, and the last command (held when a
//! sample is invalid).
struct AfsmcState {
  RuleVector b_hat;      //!< B̂: the adapted singletons [unit of u]
  double kappa_hat = 0;  //!< κ̂: the adapted switching gain [unit of u]
  double u = 0;          //!< last command [unit of u]
};

//! What one controller step computed.
struct AfsmcOutput {
  double u = 0;              //!< command, saturated to ±u_max
  double u_unsaturated = 0;  //!< u_fuzzy + u_switching
  double u_fuzzy = 0;        //!< b̂ᵀw(s), Eq. (48)
  double u_switching = 0;    //!< −d·κ̂·sgn(s) (or sat(s/Φ)), Eq. (55)
  bool adapted = false;      //!< the adaptive laws ran (not in the dead zone, not frozen)
  bool valid = true;         //!< false: s or Ts was not finite; command held, nothing adapted
};

//! The state at t = 0: B̂ = B̂(0), κ̂ = κ̂(0), u = 0.
[[nodiscard]] inline AfsmcState initial_state(const AfsmcParameters& p) {
  return AfsmcState{p.b0, p.kappa0, 0.0};
}

//! The σ of the leakage for an estimate `distance` from its initial value: the fixed σ, or
//! Ioannou's switching σ (leakage_bound M0 > 0): 0 within M0, σ beyond 2·M0, linear between.
[[nodiscard]] inline double leakage_rate(const AfsmcParameters& p, double distance) noexcept {
  if (p.leakage_bound <= 0.0) return p.leakage;
  const double m0 = p.leakage_bound;
  if (distance <= m0) return 0.0;
  if (distance >= 2.0 * m0) return p.leakage;
  return p.leakage * (distance / m0 - 1.0);
}

//! One sampled controller step at sliding variable s, control period Ts [s]: returns the command
//! for [t_k, t_k + Ts) and advances B̂, κ̂ over the period by forward Euler from the sample's s
//! (what a real controller does; the command uses the estimates of t_k). Defined behaviour for
//! a non-finite s or Ts: the last command is held and nothing adapts. Allocates nothing.
inline AfsmcOutput step(const AfsmcParameters& p, AfsmcState& x, double s, double Ts) noexcept {
  AfsmcOutput out;
  if (!std::isfinite(s) || !std::isfinite(Ts) || !(Ts > 0.0)) {
    out.u = out.u_unsaturated = x.u;
    out.valid = false;
    return out;
  }
  const double d = p.direction;
  const RuleVector w = p.partition.firing_strengths(s);                 // Eq. (42)
  out.u_fuzzy = singleton_output(x.b_hat, w);                           // Eq. (48)
  out.u_switching = -d * x.kappa_hat * switching(s, p.boundary_layer);  // Eq. (55)
  out.u_unsaturated = out.u_fuzzy + out.u_switching;                    // Eq. (49)
  out.u = clamp(out.u_unsaturated, -p.u_max, p.u_max);

  // The error the estimates adapt on: s (the paper), s_Δ = s − Φ·sat(s/Φ), and through a
  // continuous dead zone e − ε·sat(e/ε).
  double e_b = s, e_k = s;
  if (p.adapt_on_s_delta != SDeltaAdaptation::none) {
    const double s_delta = s - p.boundary_layer * sat(s / p.boundary_layer);
    e_k = s_delta;
    if (p.adapt_on_s_delta == SDeltaAdaptation::all) e_b = s_delta;
  }
  if (p.continuous_dead_zone && p.dead_zone > 0.0) {
    e_b -= p.dead_zone * sat(e_b / p.dead_zone);
    e_k -= p.dead_zone * sat(e_k / p.dead_zone);
  }
  const bool hard_dead_zone = !p.continuous_dead_zone && std::abs(s) < p.dead_zone;

  // Both adaptive laws move u in the direction −d·sgn(s).
  const double push = -d * s;
  const bool frozen = p.freeze_on_saturation && ((out.u_unsaturated > p.u_max && push > 0.0) ||
                                                 (out.u_unsaturated < -p.u_max && push < 0.0));
  out.adapted = !hard_dead_zone && !frozen;

  const double b_rate = out.adapted ? -d * p.alpha1 * e_b : 0.0;           // Eq. (54): × w
  const double kappa_rate = out.adapted ? p.alpha2 * std::abs(e_k) : 0.0;  // Eq. (56)
  const Eigen::Index n = x.b_hat.size();
  const double sigma_b =
      p.leakage_bound > 0.0 ? leakage_rate(p, (x.b_hat - p.b0).norm()) : p.leakage;
  for (Eigen::Index r = 0; r < n; ++r) {
    const double db = b_rate * w[r] - sigma_b * (x.b_hat[r] - p.b0[r]);
    x.b_hat[r] = clamp(x.b_hat[r] + Ts * db, p.b_min, p.b_max);
  }
  const double dkappa =
      kappa_rate - leakage_rate(p, std::abs(x.kappa_hat - p.kappa0)) * (x.kappa_hat - p.kappa0);
  x.kappa_hat = clamp(x.kappa_hat + Ts * dkappa, 0.0, p.kappa_max);
  x.u = out.u;
  return out;
}

//! Parameters and state of one channel together, for callers that want one object.
struct AfsmcChannel {
  AfsmcParameters params;
  AfsmcState state;

  explicit AfsmcChannel(AfsmcParameters p) : params(std::move(p)) {
    params.validate();
    state = initial_state(params);
  }
  AfsmcOutput step(double s, double Ts) noexcept { return afsmc::step(params, state, s, Ts); }
  void reset() { state = initial_state(params); }
};

}  // namespace afsmc
