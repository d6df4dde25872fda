#pragma once

#include <array>

#include "afsmc/surface/backstepping_surface.hpp"

namespace afsmc {

//! The designer's choices for a chain surface: the z₁-loop's Hurwitz polynomial (φ₁ asks for
//! z̃₁^(rz) = −Σᵢ cᵢ·z̃₁^(i)), the gains K₁ … K_{rx−1} of Eq. (27) and its continuation, and the
//! form.
struct ChainSurfaceGains {
  std::array<double, 4> c{};  //!< c₀ … c_{rz−1} > 0, a Hurwitz polynomial sʳᶻ + Σ cᵢ sⁱ
  std::array<double, 4> k{};  //!< K₁ … K_{rx−1} > 0
  BacksteppingForm form = BacksteppingForm::paper;
};

}  // namespace afsmc
