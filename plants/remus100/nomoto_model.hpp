#pragma once

#include <Eigen/Core>
#include <cmath>

#include "afsmc/parameter_error.hpp"
#include "plants/remus100/reduced_yaw_model.hpp"

namespace afsmc::plants::remus100 {

//! The first-order Nomoto model of the yaw mode, T·ṙ + r = K·δr (Nomoto et al. 1957; Fossen
//! 2021, ch. 7), the model Fossen's heading autopilots are designed on. `fit_nomoto` reduces the
//! linearized 2-state model of Eq. (81) at v = r = 0,
//!   r/δr = K·(1 + T3·s) / ((1 + T1·s)(1 + T2·s)),   T = T1 + T2 − T3,
//! (as Fossen's MSS exNomoto.m), matching the static gain and the low-frequency phase. For REMUS
//! (Prestero's coefficients, u0 = 1.54 m/s) the sway–yaw mode is directionally unstable: T < 0
//! (T ≈ −1.17 s, K ≈ 1.14), and K/T < 0 since +δr turns to port. Uses no sway velocity, so a
//! controller built on it needs no (current-dependent) v measurement.
struct NomotoModel {
  double T = 1.0;  //!< time constant T ≠ 0 [s] (negative: directionally unstable)
  double K = 1.0;  //!< gain K ≠ 0 [1/s]

  //! ṙ at δr = 0: −r/T [rad/s²].
  [[nodiscard]] double drift(double r) const noexcept { return -r / T; }
  //! ∂ṙ/∂δr = K/T [1/s²].
  [[nodiscard]] double input_gain() const noexcept { return K / T; }
};

//! T and K from the linearization of `m` at v = r = 0. The Jacobian is taken by central
//! differences extrapolated (Richardson) from steps h and 2h: exact for the linear terms and
//! for the odd quadratic ones (Yvv·v|v| …), whose plain central difference would leave an O(h)
//! error. Throws ParameterError if the linearized model has no finite first-order reduction.
[[nodiscard]] inline NomotoModel fit_nomoto(const ReducedYawModel& m) {
  constexpr double h = 1e-4;
  const auto derivative = [](auto&& f) -> Eigen::Vector2d {
    const Eigen::Vector2d d1 = (f(h) - f(-h)) / (2.0 * h);
    const Eigen::Vector2d d2 = (f(2.0 * h) - f(-2.0 * h)) / (4.0 * h);
    return 2.0 * d1 - d2;
  };
  const Eigen::Vector2d a_v = derivative([&](double v) { return m.drift(v, 0.0); });
  const Eigen::Vector2d a_r = derivative([&](double r) { return m.drift(0.0, r); });
  const Eigen::Vector2d b = m.input_gain();
  // r/δ = (b2·s + n0) / (s² − tr·s + det), n0 = a21·b1 − a11·b2 (A = [a_v a_r]).
  const double tr = a_v[0] + a_r[1];
  const double det = a_v[0] * a_r[1] - a_r[0] * a_v[1];
  const double n0 = a_v[1] * b[0] - a_v[0] * b[1];
  require(std::isfinite(det) && det != 0.0 && std::isfinite(n0) && n0 != 0.0, "nomoto",
          "the linearized yaw model has no first-order Nomoto reduction");
  NomotoModel n;
  n.K = n0 / det;  // static gain
  const double T3 = b[1] / n0;
  n.T = -tr / det - T3;  // T1 + T2 − T3, with T1·T2 = 1/det, T1 + T2 = −tr/det
  require(std::isfinite(n.T) && n.T != 0.0, "nomoto", "the Nomoto time constant is zero");
  return n;
}

}  // namespace afsmc::plants::remus100
