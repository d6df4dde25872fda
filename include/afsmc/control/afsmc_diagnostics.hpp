#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "afsmc/control/afsmc_channel.hpp"
#include "afsmc/fuzzy/singleton_fuzzy_system.hpp"

namespace afsmc {

//! The slope of the fuzzy map u_f(s) = B̂ᵀw(s) (Eq. (48)) at s = 0, signed so that it is positive
//! where the map opposes s in the control direction (stabilizing feedback): −d·du_f/ds, by a
//! central difference over a thousandth of the narrowest rule [unit of u per unit of s].
[[nodiscard]] inline double stabilizing_slope(const AfsmcParameters& p,
                                              const RuleVector& b) noexcept {
  double width = std::numeric_limits<double>::infinity();
  for (Eigen::Index r = 0; r < p.partition.widths.size(); ++r)
    width = std::min(width, p.partition.widths[r]);
  const double h = 1e-3 * (std::isfinite(width) ? width : 1.0);
  const double up = singleton_output(b, p.partition.firing_strengths(h));
  const double down = singleton_output(b, p.partition.firing_strengths(-h));
  return -p.direction * (up - down) / (2.0 * h);
}

//! What a run of the AFSMC law did with its estimates (AfsmcDiagnostics), for metrics.json's
//! `diagnostics` and the warnings.
struct AfsmcDiagnosticsResult {
  double slope_start = 0;  //!< stabilizing_slope of B̂(0)
  double slope_end = 0;    //!< stabilizing_slope of the final B̂
  double slope_scale = 0;  //!< the largest |B̂(0)| or u_max (finite), per unit of the widest rule
  double b_distance = 0;   //!< ‖B̂ − B̂(0)‖ at the end [unit of u]
  //! Fractions of the control periods with a singleton on a (finite) projection bound, and with
  //! κ̂ on its (finite) upper bound.
  double b_at_bound_fraction = 0, kappa_at_max_fraction = 0;
  //! The switching term's share of the command: Σ|u_switching| / Σ(|u_fuzzy| + |u_switching|).
  double switching_share = std::numeric_limits<double>::quiet_NaN();
  //! Fraction of the control periods whose command jumped by more than half the actuator's range
  //! u_max from the previous one (chattering of a sgn law); NaN without a finite u_max.
  double jump_fraction = std::numeric_limits<double>::quiet_NaN();
  //! Of the periods where the law adapted with |s| beyond its band (the boundary layer, else
  //! the dead zone), the fraction in which κ̂ did not rise (Eq. (56) makes it rise there, unless
  //! a leakage beyond M0 or the projection holds it); NaN without such periods.
  double kappa_held_fraction = std::numeric_limits<double>::quiet_NaN();
  std::int64_t periods = 0;
};

//! Online diagnostics of one AFSMC channel, updated every control period with the estimates
//! before the step, the state after it and the step's output: O(1) memory, no allocation.
class AfsmcDiagnostics {
 public:
  void update(const AfsmcParameters& p, double kappa_before, const AfsmcState& after,
              const AfsmcOutput& out, double s) noexcept {
    if (!out.valid) return;
    ++periods_;
    // Only a projection has bounds to sit on.
    if (p.b_min > -std::numeric_limits<double>::infinity() ||
        p.b_max < std::numeric_limits<double>::infinity())
      b_at_bound_ += after.b_hat.minCoeff() <= p.b_min || after.b_hat.maxCoeff() >= p.b_max;
    kappa_at_max_ += after.kappa_hat >= p.kappa_max;
    abs_switching_ += std::abs(out.u_switching);
    abs_fuzzy_ += std::abs(out.u_fuzzy);
    jumps_ += periods_ > 1 && std::abs(out.u - u_previous_) > p.u_max;  // > half of 2·u_max
    u_previous_ = out.u;
    const double band = p.boundary_layer > 0.0 ? p.boundary_layer : p.dead_zone;
    if (out.adapted && std::abs(s) > band) {
      ++adapted_outside_;
      held_ += after.kappa_hat <= kappa_before;
    }
  }

  [[nodiscard]] AfsmcDiagnosticsResult result(const AfsmcParameters& p,
                                              const AfsmcState& x) const noexcept {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    AfsmcDiagnosticsResult r;
    r.periods = periods_;
    r.slope_start = stabilizing_slope(p, p.b0);
    r.slope_end = stabilizing_slope(p, x.b_hat);
    double b_scale = std::isfinite(p.u_max) ? p.u_max : 0.0;
    double width = 0;
    for (Eigen::Index k = 0; k < p.b0.size(); ++k)
      b_scale = std::max(b_scale, std::abs(p.b0[k]));
    for (Eigen::Index k = 0; k < p.partition.widths.size(); ++k)
      width = std::max(width, p.partition.widths[k]);
    r.slope_scale = width > 0.0 ? b_scale / width : kNaN;
    r.b_distance = (x.b_hat - p.b0).norm();
    const auto n = static_cast<double>(std::max<std::int64_t>(periods_, 1));
    r.b_at_bound_fraction = static_cast<double>(b_at_bound_) / n;
    r.kappa_at_max_fraction = static_cast<double>(kappa_at_max_) / n;
    const double total = abs_switching_ + abs_fuzzy_;
    r.switching_share = total > 0.0 ? abs_switching_ / total : kNaN;
    r.jump_fraction =
        std::isfinite(p.u_max) && periods_ > 1 ? static_cast<double>(jumps_) / (n - 1.0) : kNaN;
    r.kappa_held_fraction = adapted_outside_ > 0
                                ? static_cast<double>(held_) / static_cast<double>(adapted_outside_)
                                : kNaN;
    return r;
  }

 private:
  std::int64_t periods_ = 0, b_at_bound_ = 0, kappa_at_max_ = 0, jumps_ = 0;
  std::int64_t adapted_outside_ = 0, held_ = 0;
  double abs_switching_ = 0, abs_fuzzy_ = 0, u_previous_ = 0;
};

//! What is wrong with a run of the AFSMC law, in words (empty for a healthy run): thresholds
//! stated in docs/outputs.md ("warnings").
[[nodiscard]] inline std::vector<std::string> afsmc_warnings(const AfsmcDiagnosticsResult& d) {
  std::vector<std::string> w;
  const auto percent = [](double f) { return std::to_string(std::lround(100.0 * f)) + " %"; };
  if (std::isfinite(d.slope_scale) && d.slope_end < d.slope_start - 0.25 * d.slope_scale)
    w.emplace_back(
        "the adaptation turned the fuzzy map's slope at s = 0 against the control "
        "direction (B̂ adapts the wrong way?)");
  if (d.b_at_bound_fraction > 0.5)
    w.emplace_back("B̂ sat on a projection bound " + percent(d.b_at_bound_fraction) + " of the run");
  if (d.kappa_at_max_fraction > 0.5)
    w.emplace_back("κ̂ sat on its upper bound " + percent(d.kappa_at_max_fraction) + " of the run");
  if (d.kappa_held_fraction > 0.9)
    w.emplace_back("κ̂ did not rise in " + percent(d.kappa_held_fraction) +
                   " of the periods it adapted with s outside the band (κ̂ adapts the wrong way?)");
  if (d.jump_fraction > 0.01)
    w.emplace_back("the command jumped by more than half its range in " + percent(d.jump_fraction) +
                   " of the control periods (chattering)");
  return w;
}

}  // namespace afsmc
