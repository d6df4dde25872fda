#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "afsmc/math/kinematics.hpp"
#include "afsmc/parameter_error.hpp"
#include "plants/remus100/remus100_coefficients.hpp"
#include "plants/remus100/remus100_parameters.hpp"

namespace afsmc::plants::remus100 {

using Vector6d = Eigen::Matrix<double, 6, 1>;  //!< ν, τ: [u v w p q r], [X Y Z K M N]
using Matrix6d = Eigen::Matrix<double, 6, 6>;  //!< M = M_RB + M_A
//! x = [ν; η] = [u v w p q r | x y z φ θ ψ]: body FRD velocities (absolute, i.e. over ground)
//! [m/s, rad/s]; NED position [m] and ZYX Euler angles [rad].
using State = Eigen::Matrix<double, 12, 1>;
using FinVector = Eigen::Vector2d;  //!< δ = [δs, δr]: stern planes, rudders [rad]

//! Positions in State (Eigen::Index, so x[StateIndex::theta] needs no cast).
struct StateIndex {
  static constexpr Eigen::Index u = 0, v = 1, w = 2, p = 3, q = 4, r = 5;
  static constexpr Eigen::Index x = 6, y = 7, z = 8, phi = 9, theta = 10, psi = 11;
};

//! Positions in FinVector.
struct FinIndex {
  static constexpr Eigen::Index stern = 0;   //!< δs, depth/pitch: +δs → nose down
  static constexpr Eigen::Index rudder = 1;  //!< δr, heading: +δr → r < 0 (port turn)
};

//! The mass matrix M = M_RB + M_A of Prestero's model about the body origin (the centre of
//! buoyancy): Fossen's M_RB with r_g = [xg yg zg] and Prestero's added mass (thesis eq. 6.9;
//! docs/plant.md, "Structure of the equations"). Symmetric for the canonical set (Yṙ = Nv̇, Zq̇ =
//! Mẇ).
[[nodiscard]] inline Matrix6d mass_matrix(const Remus100Coefficients& c) {
  const double m = c.m;
  Matrix6d mm;
  mm << m - c.Xudot, 0, 0, 0, m * c.zg, -m * c.yg,              //
      0, m - c.Yvdot, 0, -m * c.zg, 0, m * c.xg - c.Yrdot,      //
      0, 0, m - c.Zwdot, m * c.yg, -m * c.xg - c.Zqdot, 0,      //
      0, -m * c.zg, m * c.yg, c.Ixx - c.Kpdot, 0, 0,            //
      m * c.zg, 0, -m * c.xg - c.Mwdot, 0, c.Iyy - c.Mqdot, 0,  //
      -m * c.yg, m * c.xg - c.Nvdot, 0, 0, 0, c.Izz - c.Nrdot;
  return mm;
}

//! ν_r = ν − ν_c, ν_c = [R(Θ)ᵀ·v_c; 0 0 0]: the velocity relative to the water [m/s, rad/s] for
//! an irrotational current v_c [m/s] given in NED.
[[nodiscard]] inline Vector6d relative_velocity(const State& x,
                                                const Eigen::Vector3d& current_ned) noexcept {
  const Eigen::Matrix3d r = rotation_ned_from_body(Eigen::Vector3d(x.tail<3>()));
  Vector6d nu_r = x.head<6>();
  nu_r.head<3>() -= r.transpose() * current_ned;
  return nu_r;
}

//! Earth-frame (NED) velocity ṗ = R(Θ)·[u v w] [m/s] of a state (absolute ν).
[[nodiscard]] inline Eigen::Vector3d velocity_ned(const State& x) noexcept {
  return rotation_ned_from_body(Eigen::Vector3d(x.tail<3>())) * x.head<3>();
}

//! The full nonlinear 6-DOF REMUS 100 model of Prestero (2001), thesis eqs. 6.7/6.9 (the paper's
//! Eqs. (63)–(68) and (88)–(93), with the print's omissions restored; docs/plant.md):
//!   M·ν̇_r = τ(ν_r, Θ, δ),   ν̇ = ν̇_r − [ω × v_c,body; 0],   η̇ = J(Θ)·ν
//! τ holds hydrostatics, quadratic and cross-flow drag, rigid-body and added-mass Coriolis terms,
//! combined body lift/Munk moment, fin lift ∝ u_r²·δ and the constant propeller Xprop, Kprop.
//! A value type: parameters only, `derivative` is const and allocation-free. M is inverted once,
//! here; build a new plant to change a coefficient (see remus100_parameters.hpp).
class Remus100 {
 public:
  //! Throws ParameterError for a non-finite coefficient, m ≤ 0, an asymmetric or indefinite M, or
  //! a fin coefficient factor that is negative or not finite.
  //! `fin_coefficient_factor` multiplies Yuudr, Zuuds, Muuds, Nuudr in this plant only (paper
  //! §5.2: "+100 %" = 2.0); controllers keep the nominal values.
  explicit Remus100(const Remus100Coefficients& coefficients = {},
                    double fin_coefficient_factor = 1.0)
      : c_(coefficients), fin_factor_(fin_coefficient_factor) {
    validate(c_);
    require_non_negative(fin_factor_, "fin_coefficient_factor");
    require(c_.Yrdot == c_.Nvdot, "Yrdot",
            "the added-mass matrix must be symmetric: Yrdot = Nvdot (got " +
                std::to_string(c_.Yrdot) + " and " + std::to_string(c_.Nvdot) + ")");
    require(c_.Zqdot == c_.Mwdot, "Zqdot",
            "the added-mass matrix must be symmetric: Zqdot = Mwdot (got " +
                std::to_string(c_.Zqdot) + " and " + std::to_string(c_.Mwdot) + ")");
    mass_ = plants::remus100::mass_matrix(c_);
    const Eigen::LLT<Matrix6d> llt(mass_);
    require(llt.info() == Eigen::Success, "mass_matrix",
            "M = M_RB + M_A is not positive definite (check m, inertias and added masses)");
    mass_inverse_ = llt.solve(Matrix6d::Identity());
    yuudr_ = fin_factor_ * c_.Yuudr;
    zuuds_ = fin_factor_ * c_.Zuuds;
    muuds_ = fin_factor_ * c_.Muuds;
    nuudr_ = fin_factor_ * c_.Nuudr;
  }

  //! The coefficients the plant was built with (nominal fin coefficients, unscaled).
  [[nodiscard]] const Remus100Coefficients& coefficients() const noexcept { return c_; }
  //! The factor on the fin coefficients (1 = nominal).
  [[nodiscard]] double fin_coefficient_factor() const noexcept { return fin_factor_; }
  //! M = M_RB + M_A [kg, kg m, kg m²].
  [[nodiscard]] const Matrix6d& mass_matrix() const noexcept { return mass_; }
  //! M⁻¹, computed once at construction.
  [[nodiscard]] const Matrix6d& inverse_mass_matrix() const noexcept { return mass_inverse_; }

  //! Hydrostatic (restoring) forces and moments [N, N m] in the body frame, X_HS … N_HS of the
  //! paper's Eqs. (88)–(93): −g(η) of Fossen (2021, Ch. 4) with W at r_g and B at r_b. The K_HS
  //! yg-term has Fossen's sign (the structure note of docs/plant.md ("Sources of the reference
  //! data") printed the opposite; zero for yg = yb = 0).
  [[nodiscard]] Vector6d hydrostatic_forces(const EulerTrig& t) const noexcept {
    const double net = c_.W - c_.B;                 // W − B [N], −7 N canonical
    const double gx = c_.xg * c_.W - c_.xb * c_.B;  // [N m]
    const double gy = c_.yg * c_.W - c_.yb * c_.B;  // [N m]
    const double gz = c_.zg * c_.W - c_.zb * c_.B;  // [N m]
    Vector6d tau;
    tau << -net * t.stheta,                               // X_HS
        net * t.ctheta * t.sphi,                          // Y_HS
        net * t.ctheta * t.cphi,                          // Z_HS
        gy * t.ctheta * t.cphi - gz * t.ctheta * t.sphi,  // K_HS
        -gz * t.stheta - gx * t.ctheta * t.cphi,          // M_HS
        gx * t.ctheta * t.sphi + gy * t.stheta;           // N_HS
    return tau;
  }

  //! Fin forces and moments [N, N m] at water-relative surge u_r [m/s] for deflections
  //! δ = [δs, δr] [rad]: [0, Yuudr·u²δr, Zuuds·u²δs, 0, Muuds·u²δs, Nuudr·u²δr]·factor
  //! (thesis Tab. 4.2/4.3; the paper's Eq. (65) at u = u_r).
  [[nodiscard]] Vector6d fin_forces(double u_r, const FinVector& delta) const noexcept {
    const double uu = u_r * u_r;
    const double ds = delta[FinIndex::stern], dr = delta[FinIndex::rudder];
    Vector6d tau;
    tau << 0.0, yuudr_ * uu * dr, zuuds_ * uu * ds, 0.0, muuds_ * uu * ds, nuudr_ * uu * dr;
    return tau;
  }

  //! τ(ν_r, Θ, δ) [N, N m]: the right-hand sides of thesis eq. 6.7 (paper Eqs. (88)–(93)) at the
  //! water-relative velocity ν_r, including the rigid-body Coriolis terms moved to the right.
  [[nodiscard]] Vector6d forces(const Vector6d& nu_r, const EulerTrig& t,
                                const FinVector& delta) const noexcept {
    const Remus100Coefficients& c = c_;
    const double u = nu_r[0], v = nu_r[1], w = nu_r[2];
    const double p = nu_r[3], q = nu_r[4], r = nu_r[5];
    const double m = c.m, xg = c.xg, yg = c.yg, zg = c.zg;
    const double au = std::abs(u), av = std::abs(v), aw = std::abs(w);
    const double ap = std::abs(p), aq = std::abs(q), ar = std::abs(r);

    Vector6d tau = hydrostatic_forces(t);
    // Surge, Eq. (88).
    tau[0] += c.Xuu * u * au + (c.Xwq - m) * w * q + (c.Xqq + m * xg) * q * q +
              (c.Xvr + m) * v * r + (c.Xrr + m * xg) * r * r - m * yg * p * q - m * zg * p * r +
              c.Xprop;
    // Sway, Eq. (89); −m·zg·qr from Fossen's C_RB (the paper prints +m·zg·qr; docs/plant.md).
    tau[1] += c.Yvv * v * av + c.Yrr * r * ar + m * yg * (r * r + p * p) + (c.Yur - m) * u * r +
              (c.Ywp + m) * w * p + (c.Ypq - m * xg) * p * q + c.Yuv * u * v - m * zg * q * r;
    // Heave, Eq. (90).
    tau[2] += c.Zww * w * aw + c.Zqq * q * aq + c.Zuw * u * w + (c.Zuq + m) * u * q +
              (c.Zvp - m) * v * p + (c.Zrp - m * xg) * r * p + m * zg * (p * p + q * q) -
              m * yg * q * r;
    // Roll, Eq. (91); m·yg·(uq − vp) (the paper prints m·(uq − vp), without yg).
    tau[3] += c.Kpp * p * ap - (c.Izz - c.Iyy) * q * r + m * yg * (u * q - v * p) -
              m * zg * (w * p - u * r) + c.Kprop;
    // Pitch, Eq. (92).
    tau[4] += c.Mww * w * aw + c.Mqq * q * aq + (c.Muq - m * xg) * u * q + c.Muw * u * w +
              (c.Mvp + m * xg) * v * p + (c.Mrp - (c.Ixx - c.Izz)) * r * p +
              m * zg * (v * r - w * q);
    // Yaw, Eq. (93).
    tau[5] += c.Nvv * v * av + c.Nrr * r * ar + (c.Nur - m * xg) * u * r +
              (c.Nwp + m * xg) * w * p + (c.Npq - (c.Iyy - c.Ixx)) * p * q -
              m * yg * (v * r - w * q) + c.Nuv * u * v;
    tau += fin_forces(u, delta);
    return tau;
  }

  //! ẋ = f(x, δ, v_c): the state derivative for actual fin deflections δ = [δs, δr] [rad] and an
  //! ocean current v_c [m/s] in NED, taken constant over the evaluation (irrotational; its own NED
  //! time derivative neglected). The dynamics are solved in ν_r (Fossen 2012, IFAC MCMC; Fossen
  //! 2021, ocean currents: for such a current the rigid-body terms keep their form in ν_r): M·ν̇_r =
  //! τ(ν_r, Θ, δ), then ν̇ = ν̇_r + [−ω × v_c,body; 0] since d/dt(Rᵀv_c) = −ω × Rᵀv_c. Kinematics use
  //! the absolute ν: ṗ = R(Θ)·[u v w], Θ̇ = T(Θ)·ω. Not finite at θ = ±90°.
  [[nodiscard]] State derivative(const State& x, const FinVector& delta,
                                 const Eigen::Vector3d& current_ned) const noexcept {
    const EulerTrig t = EulerTrig::from(Eigen::Vector3d(x.tail<3>()));
    const Eigen::Matrix3d r = rotation_ned_from_body(t);
    const Eigen::Vector3d current_body = r.transpose() * current_ned;
    const Eigen::Vector3d omega = x.segment<3>(3);
    Vector6d nu_r = x.head<6>();
    nu_r.head<3>() -= current_body;

    State dx;
    dx.head<6>().noalias() = mass_inverse_ * forces(nu_r, t, delta);
    dx.head<3>() -= omega.cross(current_body);
    dx.segment<3>(6).noalias() = r * x.head<3>();
    dx.tail<3>() = euler_rates(t, omega);
    return dx;
  }

  //! ẋ in still water.
  [[nodiscard]] State derivative(const State& x, const FinVector& delta) const noexcept {
    return derivative(x, delta, Eigen::Vector3d::Zero());
  }

 private:
  Remus100Coefficients c_;
  double fin_factor_ = 1.0;
  Matrix6d mass_;
  Matrix6d mass_inverse_;
  double yuudr_ = 0, zuuds_ = 0, muuds_ = 0, nuudr_ = 0;  // fin coefficients × factor
};

}  // namespace afsmc::plants::remus100
