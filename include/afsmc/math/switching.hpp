#pragma once

#include <algorithm>

namespace afsmc {

//! sgn(x) ∈ {−1, 0, +1}, as in Eqs. (10), (36), (55); sgn(0) = 0.
[[nodiscard]] constexpr double sign(double x) noexcept {
  return static_cast<double>((x > 0.0) - (x < 0.0));
}

//! Saturation: x clipped to [lo, hi].
[[nodiscard]] constexpr double clamp(double x, double lo, double hi) noexcept {
  return std::min(std::max(x, lo), hi);
}

//! Unit saturation sat(x) = clamp(x, −1, 1).
[[nodiscard]] constexpr double sat(double x) noexcept {
  return clamp(x, -1.0, 1.0);
}

//! The switching function of a sliding mode law: sgn(s) for Φ = 0, sat(s/Φ) for a boundary
//! layer of half-width Φ > 0 (docs/design.md §3.3).
[[nodiscard]] constexpr double switching(double s, double phi) noexcept {
  return phi > 0.0 ? sat(s / phi) : sign(s);
}

}  // namespace afsmc
