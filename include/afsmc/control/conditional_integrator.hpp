#pragma once

#include <cmath>
#include <limits>

#include "afsmc/math/switching.hpp"

namespace afsmc {

//! The project's one anti-windup: an integral that advances by forward Euler, is not advanced
//! while the output it feeds is saturated in the direction the increment would push it
//! (conditional integration), and is clamped to [lo, hi] (clamping). The two depth outer loops
//! (plants/remus100/depth_outer_loop.hpp) use it, with clamping or with conditional integration.
struct ConditionalIntegrator {
  double value = 0;                                      //!< the integral
  double lo = -std::numeric_limits<double>::infinity();  //!< clamp of the value
  double hi = std::numeric_limits<double>::infinity();

  //! Adds `increment` (the caller's Ts·rate, in its own order of operations) unless `blocked`
  //! (the downstream output saturates in the increment's direction), then clamps. A non-finite
  //! increment is ignored. Returns whether the integral advanced. Allocates nothing.
  bool add(double increment, bool blocked) noexcept {
    if (blocked || !std::isfinite(increment)) return false;
    value = clamp(value + increment, lo, hi);
    return true;
  }

  //! Whether the value sits at a clamp (|value| ≥ the bound on its side).
  [[nodiscard]] bool at_limit() const noexcept { return value >= hi || value <= lo; }
};

//! True when an output clamped at ±limit (`unclamped` its value before the clamp) would be pushed
//! further into its clamp by a change of sign `push`.
[[nodiscard]] constexpr bool clamped_towards(double unclamped, double limit, double push) noexcept {
  return (unclamped >= limit && push > 0.0) || (unclamped <= -limit && push < 0.0);
}

}  // namespace afsmc
