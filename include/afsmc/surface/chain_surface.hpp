#pragma once

#include <Eigen/Dense>
#include <array>
#include <concepts>
#include <cstddef>
#include <span>
#include <string>

#include "afsmc/math/dual.hpp"
#include "afsmc/parameter_error.hpp"
#include "afsmc/reference/reference_signal.hpp"
#include "afsmc/surface/backstepping_surface.hpp"
#include "afsmc/surface/chain_surface_gains.hpp"
#include "afsmc/surface/hurwitz_surface.hpp"

namespace afsmc {

//! An under-actuated chain in the form of the paper's Eq. (14), as the nonlinear surface builder
//! needs it. Its chain coordinates ξ = [z₁, ż₁, …, z₁^(rz−1), x₁, ẋ₁, …, x₁^(rx−1)] are functions
//! of the plant's nominal state q (N values); z₁ is the output no input reaches, x₁ the one the
//! input u drives (x₁^(rx) = f₂ + g₂₂·u). The *design model* of the z₁-subsystem, Eq. (17):
//! z₁^(rz) = f₁*(ξ) + g₁(ξ)·x̃₁ (x̃₁ = x₁d − x₁, x₁d = 0: the driven output is regulated to the
//! equilibrium), has no input in it: it is what the virtual controls φⱼ are built on. The nominal
//! plant q̇ = f(q) + g(q)·u is what Eq. (32) differentiates s along. Every function is a
//! template on the scalar type (double or nested afsmc::Dual) and allocates nothing.
template <class C>
concept ChainModel = requires(const C& c, const std::array<double, C::N>& q,
                              const std::array<double, C::rz + C::rx>& xi) {
  requires C::rz >= 1 && C::rx >= 1 && C::rz <= 4 && C::rx <= 5;  // ChainSurfaceGains' sizes
  { c.coordinates(q) } -> std::same_as<std::array<double, C::rz + C::rx>>;
  { c.f1_star(xi) } -> std::same_as<double>;
  { c.g1(xi) } -> std::same_as<double>;
  { c.drift(q) } -> std::same_as<std::array<double, C::N>>;
  { c.input(q) } -> std::same_as<std::array<double, C::N>>;
};

//! What a chain surface gives the channel at one sample: s (Eq. (31)), its derivative along the
//! nominal model as ṡ = drift + gain·u (Eq. (32): drift = x₁d^(rx) − f₂ − E_x − E_z, gain = −g₂₂
//! − ∂φ/∂ξ·(input part)), and the first backstepping error e₁ = x̃₁ − φ₁ (Eq. (21)) with its rate
//! along the design model (what an attitude law regulates: φ₁ is then its outer loop).
struct ChainSample {
  double s = 0;
  double drift = 0;
  double gain = 0;
  double e1 = 0;
  double e1_rate = 0;
  double phi1 = 0;     //!< the virtual control φ₁ of Eq. (21), x̃₁ asked of the driven output
  double x_drift = 0;  //!< f₂ of x₁^(rx) = f₂ + g₂₂·u on the nominal model (Eq. (14))
  double x_gain = 0;   //!< g₂₂
};

//! The sliding surface of a nonlinear under-actuated chain, Eqs. (15)–(31), with the derivative
//! terms E_x, E_z of Eq. (32) — the nonlinear counterpart of backstepping_surface().
//!
//! φ₁(Z̃₁) = (Σᵢ cᵢ·z̃₁^(i) + z₁d^(rz)) / g₁(0): with g₁ = g₁(0) and f₁* = 0 the z₁-loop is
//! z̃₁^(rz) = −Σ cᵢ z̃₁^(i) on x̃₁ = φ₁ (Eq. (18)); V₁ = ½ Z̃₁ᵀ P Z̃₁ with AᵀP + PA = −I for its
//! companion matrix A (Eq. (19)). Then eⱼ = x̃₁^(j−1) − φⱼ (Eqs. (21), (29)) and
//!   φⱼ₊₁ = φ̇ⱼ − Kⱼ·eⱼ + crossⱼ                                                     (Eq. (27))
//! with φ̇ⱼ the derivative along the design model, ending in s = x̃₁^(rx−1) − φ_rx (Eq. (31)).
//! The cross terms cancel those of V̇ₑ = V̇₁ + Σ eⱼ ėⱼ:
//!  - BacksteppingForm::textbook: cross₁ = (∂V₁/∂z̃₁^(rz−1))·g₁(ξ) — the print's
//!    −(∂V₁/∂z₁^(rz−1))·g₁ of Eq. (27), written in the tracking errors (z̃ = z_d − z turns its
//!    sign) — and crossⱼ = −eⱼ₋₁ for j ≥ 2; V̇ₑ = −W − Σ Kⱼeⱼ² on the design model;
//!  - BacksteppingForm::paper: no cross terms, as the paper flies its own chain (Eqs. (73)–(80);
//!    the linear builder's paper form).
//! The derivatives come from nested forward-mode duals (math/dual.hpp), exact to rounding; the
//! reference enters as its Taylor polynomial at the sample (value, rate, acceleration; its jerk
//! taken as zero). No allocation after construction.
template <ChainModel C>
class ChainSurface {
 public:
  static constexpr int rz = C::rz, rx = C::rx, n = rz + rx, N = C::N;
  template <class T>
  using Chain = std::array<T, n>;

  //! Throws ParameterError naming "c[i]", "k[j]" or "g1" (g₁(0) must not vanish).
  ChainSurface(C model, const ChainSurfaceGains& gains) : model_(std::move(model)), g_(gains) {
    for (int i = 0; i < rz; ++i)
      require_positive(g_.c[i], "c[" + std::to_string(i) + "]");
    for (int j = 0; j + 1 < rx; ++j)
      require_positive(g_.k[j], "k[" + std::to_string(j + 1) + "]");
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rz, rz);
    for (int i = 0; i + 1 < rz; ++i)
      a(i, i + 1) = 1.0;
    for (int i = 0; i < rz; ++i)
      a(rz - 1, i) = -g_.c[i];
    require(is_hurwitz(std::span<const double>(g_.c.data(), rz)), "c",
            "the polynomial s^rz + c_(rz-1) s^(rz-1) + ... + c_0 is not Hurwitz");
    // AᵀP + PA = −I by Kronecker: (I⊗Aᵀ + Aᵀ⊗I)·vec(P) = −vec(I).
    const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(rz, rz);
    Eigen::MatrixXd kron(rz * rz, rz * rz);
    for (Eigen::Index i = 0; i < rz; ++i)
      for (Eigen::Index j = 0; j < rz; ++j)
        kron.block(i * rz, j * rz, rz, rz) = id(i, j) * a.transpose() + a(j, i) * id;
    const Eigen::VectorXd p = kron.fullPivLu().solve(-id.reshaped());
    for (int i = 0; i < rz; ++i)
      dv1_[i] = p[(rz - 1) * rz + i];  // row rz−1 of P (symmetric)
    g1_0_ = model_.g1(Chain<double>{});
    require(std::isfinite(g1_0_) && g1_0_ != 0.0, "g1", "g1 at the equilibrium must be non-zero");
  }

  //! s, ṡ = drift + gain·u, e₁ and φ₁ at the nominal state q against the z₁ reference.
  [[nodiscard]] ChainSample evaluate(const std::array<double, N>& q,
                                     const ReferenceSample& z_ref) const noexcept {
    const Chain<double> xi = model_.coordinates(q);
    ChainSample out;
    out.s = surface(xi, 0.0, z_ref);
    out.phi1 = phi<1>(xi, 0.0, z_ref);
    out.e1 = -xi[rz] - out.phi1;
    using D = Dual<double>;
    const auto along = [&](const std::array<double, N>& dq, double dt) {
      std::array<D, N> qd;
      for (int i = 0; i < N; ++i)
        qd[i] = {q[i], dq[i]};
      return surface(model_.coordinates(qd), D{0.0, dt}, z_ref).d;
    };
    const std::array<double, N> f = model_.drift(q), g = model_.input(q);
    out.drift = along(f, 1.0);
    out.gain = along(g, 0.0);
    const auto top = [&](const std::array<double, N>& dq) {  // d/dt x₁^(rx−1) along dq
      std::array<D, N> qd;
      for (int i = 0; i < N; ++i)
        qd[i] = {q[i], dq[i]};
      return model_.coordinates(qd)[n - 1].d;
    };
    out.x_drift = top(f);
    out.x_gain = top(g);
    out.e1_rate = (rx >= 2 ? -xi[rz + 1] : 0.0) - derivative<1>(xi, 0.0, z_ref);
    return out;
  }

  //! s of Eq. (31) at chain coordinates ξ, τ after the reference's sample.
  template <class T>
  [[nodiscard]] T surface(const Chain<T>& xi, const T& tau, const ReferenceSample& r) const {
    return -xi[n - 1] - phi<rx>(xi, tau, r);  // x̃₁^(rx−1) − φ_rx, x₁d = 0
  }

  [[nodiscard]] const C& model() const noexcept { return model_; }
  [[nodiscard]] const ChainSurfaceGains& gains() const noexcept { return g_; }
  [[nodiscard]] double g1_at_equilibrium() const noexcept { return g1_0_; }

 private:
  // z₁d^(i)(τ) of the reference's Taylor polynomial.
  template <class T>
  static T reference(int i, const T& tau, const ReferenceSample& r) {
    switch (i) {
      case 0:
        return r.value + tau * (r.rate + 0.5 * r.acceleration * tau);
      case 1:
        return r.rate + r.acceleration * tau;
      case 2:
        return T(r.acceleration);
      default:
        return T(0.0);
    }
  }

  // The design model's field: ξ̇ with z₁^(rz) = f₁* + g₁·x̃₁ (Eq. (17)); x₁^(rx) is the input's
  // level, never needed inside the φⱼ (φⱼ depends on x₁ up to x₁^(j−2)).
  template <class T>
  [[nodiscard]] Chain<T> design_field(const Chain<T>& xi) const {
    Chain<T> f;
    for (int i = 0; i + 1 < rz; ++i)
      f[i] = xi[i + 1];
    f[rz - 1] = model_.f1_star(xi) + model_.g1(xi) * -xi[rz];
    for (int j = 0; j + 1 < rx; ++j)
      f[rz + j] = xi[rz + j + 1];
    f[n - 1] = T(0.0);
    return f;
  }

  // φ̇ⱼ along the design model (and the reference's time).
  template <int J, class T>
  [[nodiscard]] T derivative(const Chain<T>& xi, const T& tau, const ReferenceSample& r) const {
    using D = Dual<T>;
    const Chain<T> f = design_field(xi);
    Chain<D> xd;
    for (int i = 0; i < n; ++i)
      xd[i] = D{xi[i], f[i]};
    return phi<J>(xd, D{tau, T(1.0)}, r).d;
  }

  // eⱼ = x̃₁^(j−1) − φⱼ.
  template <int J, class T>
  [[nodiscard]] T error(const Chain<T>& xi, const T& tau, const ReferenceSample& r) const {
    return -xi[rz + J - 1] - phi<J>(xi, tau, r);
  }

  // φⱼ, Eqs. (21), (27) and their continuation (see the class comment).
  template <int J, class T>
  [[nodiscard]] T phi(const Chain<T>& xi, const T& tau, const ReferenceSample& r) const {
    if constexpr (J == 1) {
      T sum = reference(rz, tau, r);
      for (int i = 0; i < rz; ++i)
        sum += g_.c[i] * (reference(i, tau, r) - xi[i]);
      return sum / g1_0_;
    } else {
      T next = derivative<J - 1>(xi, tau, r) - g_.k[J - 2] * error<J - 1>(xi, tau, r);
      if (g_.form == BacksteppingForm::textbook) {
        if constexpr (J == 2) {
          T dv1 = T(0.0);  // ∂V₁/∂z̃₁^(rz−1) = (P·Z̃₁)_{rz−1}
          for (int i = 0; i < rz; ++i)
            dv1 += dv1_[i] * (reference(i, tau, r) - xi[i]);
          next += dv1 * model_.g1(xi);
        } else {
          next -= error<J - 2>(xi, tau, r);
        }
      }
      return next;
    }
  }

  C model_;
  ChainSurfaceGains g_;
  std::array<double, rz> dv1_{};
  double g1_0_ = 1.0;
};

}  // namespace afsmc
