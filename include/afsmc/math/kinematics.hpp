#pragma once

#include <Eigen/Core>
#include <cmath>

namespace afsmc {

//! Sines and cosines of the ZYX Euler angles Θ = [φ θ ψ], computed once per evaluation.
struct EulerTrig {
  double sphi, cphi, stheta, ctheta, spsi, cpsi;

  //! From Θ = [φ, θ, ψ] [rad].
  [[nodiscard]] static EulerTrig from(const Eigen::Vector3d& euler) noexcept {
    return {std::sin(euler[0]), std::cos(euler[0]), std::sin(euler[1]),
            std::cos(euler[1]), std::sin(euler[2]), std::cos(euler[2])};
  }
};

//! R(Θ) = Rz(ψ)·Ry(θ)·Rx(φ): body FRD → NED rotation (Fossen 2021, Ch. 2, ZYX convention). A body
//! vector v_b has NED coordinates R·v_b; Rᵀ maps NED to body.
[[nodiscard]] inline Eigen::Matrix3d rotation_ned_from_body(const EulerTrig& t) noexcept {
  Eigen::Matrix3d r;
  r << t.cpsi * t.ctheta, -t.spsi * t.cphi + t.cpsi * t.stheta * t.sphi,
      t.spsi * t.sphi + t.cpsi * t.cphi * t.stheta,  //
      t.spsi * t.ctheta, t.cpsi * t.cphi + t.sphi * t.stheta * t.spsi,
      -t.cpsi * t.sphi + t.stheta * t.spsi * t.cphi,  //
      -t.stheta, t.ctheta * t.sphi, t.ctheta * t.cphi;
  return r;
}

//! R(Θ) from Θ = [φ, θ, ψ] [rad].
[[nodiscard]] inline Eigen::Matrix3d rotation_ned_from_body(const Eigen::Vector3d& euler) noexcept {
  return rotation_ned_from_body(EulerTrig::from(euler));
}

//! Θ̇ = T(Θ)·ω, ω = [p q r] body angular rate [rad/s] (Fossen 2021, Ch. 2). Singular at
//! θ = ±90° (ZYX Euler angles): the result is then not finite.
[[nodiscard]] inline Eigen::Vector3d euler_rates(const EulerTrig& t,
                                                 const Eigen::Vector3d& omega) noexcept {
  const double q_part = t.sphi * omega[1] + t.cphi * omega[2];  // sφ·q + cφ·r
  return {omega[0] + t.stheta / t.ctheta * q_part, t.cphi * omega[1] - t.sphi * omega[2],
          q_part / t.ctheta};
}

}  // namespace afsmc
