#pragma once

#include <Eigen/Core>
#include <Eigen/LU>  // determinant(), inverse()
#include <cmath>

#include "afsmc/parameter_error.hpp"
#include "plants/remus100/remus100_coefficients.hpp"

namespace afsmc::plants::remus100 {

//! The reduced steering model of the paper's yaw mode, Eq. (81): ψ̇ = r and
//!   [v̇, ṙ]ᵀ = [f2, f6]ᵀ + [g21, g61]ᵀ·δr
//! at constant surge u0, level (φ = θ = 0, w = p = q = 0). f and g are the sway–yaw block of
//! Prestero's model: M_vr⁻¹·[Y, N]ᵀ with Y, N at ν = [u0, v, 0, 0, 0, r] (thesis eq. 6.7). We keep
//! v as a state rather than the paper's v = d0·ψ̇ closure (Eqs. (83)–(85)): it is the same model
//! without the extra assumption. Used by the model-based baseline and in tests.
struct ReducedYawModel {
  using State = Eigen::Vector3d;  //!< [ψ [rad], v [m/s], r [rad/s]]

  Remus100Coefficients c;
  double u0 = 1.54;              //!< constant surge [m/s]
  Eigen::Matrix2d inverse_mass;  //!< M_vr⁻¹

  ReducedYawModel(const Remus100Coefficients& coefficients, double surge)
      : c(coefficients), u0(surge) {
    require_positive(u0, "u0");
    Eigen::Matrix2d m;
    m << c.m - c.Yvdot, c.m * c.xg - c.Yrdot,  //
        c.m * c.xg - c.Nvdot, c.Izz - c.Nrdot;
    require(m.determinant() > 0.0, "mass matrix", "sway-yaw block is not positive definite");
    inverse_mass = m.inverse();
  }

  //! [f2, f6] = [v̇, ṙ] at δr = 0.
  [[nodiscard]] Eigen::Vector2d drift(double v, double r) const noexcept {
    const double Y =
        c.Yvv * v * std::abs(v) + c.Yrr * r * std::abs(r) + c.Yuv * u0 * v + (c.Yur - c.m) * u0 * r;
    const double N = c.Nvv * v * std::abs(v) + c.Nrr * r * std::abs(r) + c.Nuv * u0 * v +
                     (c.Nur - c.m * c.xg) * u0 * r;
    return inverse_mass * Eigen::Vector2d(Y, N);
  }

  //! [g21, g61] = ∂[v̇, ṙ]/∂δr. g61 < 0 with Prestero's signs: +δr turns to port.
  [[nodiscard]] Eigen::Vector2d input_gain() const noexcept {
    const double u2 = u0 * u0;
    return inverse_mass * Eigen::Vector2d(c.Yuudr * u2, c.Nuudr * u2);
  }

  [[nodiscard]] State derivative(const State& x, double delta_r) const noexcept {
    const Eigen::Vector2d a = drift(x[1], x[2]) + input_gain() * delta_r;
    return State{x[2], a[0], a[1]};
  }
};

}  // namespace afsmc::plants::remus100
