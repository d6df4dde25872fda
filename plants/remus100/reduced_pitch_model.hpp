#pragma once

#include <Eigen/Core>
#include <cmath>

#include "afsmc/parameter_error.hpp"
#include "plants/remus100/remus100_coefficients.hpp"

namespace afsmc::plants::remus100 {

//! The paper's reduced diving model, Eq. (71), the model the pitch surface Eq. (80) is designed on:
//!   ż = −u0·θ,   θ̇ = q,   q̇ = f5(θ, q) + g52·δs
//! at constant surge u0 with w ≈ 0 (Section 4.3). f5 and g52 are row "q" of the heave–pitch block
//! of the 6-DOF model (Eq. (69)): [ẇ, q̇]ᵀ = M_wq⁻¹·[Z, M]ᵀ, with Prestero's Z and M at
//! ν = [u0, 0, 0, 0, q, 0] (thesis eq. 6.7; docs/plant.md, "Structure of the equations"). A small
//! plant for tests and for the model-based baseline; the simulator flies the full model.
struct ReducedPitchModel {
  using State = Eigen::Vector3d;  //!< [z [m], θ [rad], q [rad/s]]

  Remus100Coefficients c;
  double u0 = 1.54;  //!< constant surge [m/s]
  double row_w = 0;  //!< (M_wq⁻¹)_{q,w}
  double row_q = 0;  //!< (M_wq⁻¹)_{q,q}

  ReducedPitchModel(const Remus100Coefficients& coefficients, double surge)
      : c(coefficients), u0(surge) {
    require_positive(u0, "u0");
    // Heave–pitch block of the mass matrix (docs/plant.md, "Structure of the equations").
    const double m11 = c.m - c.Zwdot, m12 = -c.m * c.xg - c.Zqdot;
    const double m21 = -c.m * c.xg - c.Mwdot, m22 = c.Iyy - c.Mqdot;
    const double det = m11 * m22 - m12 * m21;
    require(det > 0.0, "mass matrix", "heave-pitch block is not positive definite");
    row_w = -m21 / det;
    row_q = m11 / det;
  }

  //! g52 = ∂q̇/∂δs [1/s² per rad]. Negative with Prestero's signs: +δs pitches the nose down.
  [[nodiscard]] double g52() const noexcept {
    const double u2 = u0 * u0;
    return row_w * c.Zuuds * u2 + row_q * c.Muuds * u2;
  }

  //! f5(θ, q) = q̇ at δs = 0 [rad/s²].
  [[nodiscard]] double f5(double theta, double q) const noexcept {
    const double Z = (c.W - c.B) * std::cos(theta) + c.Zqq * q * std::abs(q) +
                     (c.Zuq + c.m) * u0 * q + c.m * c.zg * q * q;
    const double M = -(c.zg * c.W - c.zb * c.B) * std::sin(theta) -
                     (c.xg * c.W - c.xb * c.B) * std::cos(theta) + c.Mqq * q * std::abs(q) +
                     (c.Muq - c.m * c.xg) * u0 * q;
    return row_w * Z + row_q * M;
  }

  //! ẋ of Eq. (71) for stern-plane angle δs [rad].
  [[nodiscard]] State derivative(const State& x, double delta_s) const noexcept {
    return State{-u0 * x[1], x[2], f5(x[1], x[2]) + g52() * delta_s};
  }
};

}  // namespace afsmc::plants::remus100
