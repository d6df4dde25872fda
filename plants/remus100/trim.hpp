#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

#include "afsmc/parameter_error.hpp"
#include "plants/remus100/remus100.hpp"

namespace afsmc::plants::remus100 {

//! Settings of solve_trim.
struct TrimOptions {
  double heading = 0.0;         //!< ψ [rad] of the trim (the trim does not depend on it)
  double initial_surge = 1.54;  //!< Newton's start u [m/s] (all other unknowns start at 0)
  int max_iterations = 50;      //!< Newton iterations, ≥ 1
  double tolerance = 1e-12;     //!< converged when ‖F‖∞ ≤ tolerance [m/s², rad/s², m/s]
  double jacobian_step = 1e-6;  //!< central-difference step [m/s, rad]

  //! Throws ParameterError naming the offending option.
  void validate() const {
    require_finite(heading, "heading");
    require_positive(initial_surge, "initial_surge");
    require(max_iterations >= 1, "max_iterations", "must be >= 1");
    require_positive(tolerance, "tolerance");
    require_positive(jacobian_step, "jacobian_step");
  }
};

//! A straight-and-level trim.
struct TrimResult {
  State state = State::Zero();         //!< x at the trim: ν = [u v w 0 0 0], η = [0 0 0 φ θ ψ]
  FinVector fins = FinVector::Zero();  //!< [δs, δr] [rad] that hold it
  double residual = 0.0;   //!< ‖F‖∞ = max(|ν̇_i|, |ż|) at the result [m/s², rad/s², m/s]
  int iterations = 0;      //!< Newton iterations used
  bool converged = false;  //!< residual ≤ tolerance
};

namespace detail {

using TrimVector = Eigen::Matrix<double, 7, 1>;  // [u v w φ θ δs δr]

inline State trim_state(const TrimVector& xi, double heading) noexcept {
  State x = State::Zero();
  x[StateIndex::u] = xi[0];
  x[StateIndex::v] = xi[1];
  x[StateIndex::w] = xi[2];
  x[StateIndex::phi] = xi[3];
  x[StateIndex::theta] = xi[4];
  x[StateIndex::psi] = heading;
  return x;
}

// F(ξ) = [ν̇; ż]: zero at a straight-and-level trim (p = q = r = 0 ⇒ Θ̇ = 0 too).
inline TrimVector trim_residual(const Remus100& plant, const TrimVector& xi,
                                double heading) noexcept {
  const State dx = plant.derivative(trim_state(xi, heading), FinVector(xi[5], xi[6]));
  TrimVector f;
  f.head<6>() = dx.head<6>();
  f[6] = dx[StateIndex::z];
  return f;
}

}  // namespace detail

//! Straight-and-level running at the constant thrust Xprop in still water: p = q = r = 0,
//! constant heading, ż = 0; solves ν̇ = 0 and ż = 0 for the 7 unknowns u, v, w, φ, θ, δs, δr by
//! Newton's method with a central-difference Jacobian and a backtracking line search (damped
//! Newton). Fixed-size and bounded: at most max_iterations iterations, each with at most 30
//! step halvings; it stops early when no step decreases ‖F‖. Fin limits are not imposed: check
//! |fins| against the actuator's limit. Throws ParameterError for invalid options.
[[nodiscard]] inline TrimResult solve_trim(const Remus100& plant, const TrimOptions& options = {}) {
  options.validate();
  using detail::TrimVector;
  TrimVector xi = TrimVector::Zero();
  xi[0] = options.initial_surge;
  TrimVector f = detail::trim_residual(plant, xi, options.heading);
  double norm = f.lpNorm<Eigen::Infinity>();

  TrimResult result;
  int iteration = 0;
  while (iteration < options.max_iterations && std::isfinite(norm) && norm > options.tolerance) {
    ++iteration;
    Eigen::Matrix<double, 7, 7> jacobian;
    for (int j = 0; j < 7; ++j) {
      TrimVector plus = xi, minus = xi;
      plus[j] += options.jacobian_step;
      minus[j] -= options.jacobian_step;
      jacobian.col(j) = (detail::trim_residual(plant, plus, options.heading) -
                         detail::trim_residual(plant, minus, options.heading)) /
                        (2.0 * options.jacobian_step);
    }
    const Eigen::FullPivLU<Eigen::Matrix<double, 7, 7>> lu(jacobian);
    if (!lu.isInvertible()) break;
    const TrimVector step = lu.solve(-f);
    double alpha = 1.0;
    bool accepted = false;
    for (int halving = 0; halving < 30; ++halving, alpha *= 0.5) {
      const TrimVector candidate = xi + alpha * step;
      const TrimVector f_candidate = detail::trim_residual(plant, candidate, options.heading);
      const double norm_candidate = f_candidate.lpNorm<Eigen::Infinity>();
      if (std::isfinite(norm_candidate) && norm_candidate < norm) {
        xi = candidate;
        f = f_candidate;
        norm = norm_candidate;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }

  result.state = detail::trim_state(xi, options.heading);
  result.fins = FinVector(xi[5], xi[6]);
  result.residual = norm;
  result.iterations = iteration;
  result.converged = std::isfinite(norm) && norm <= options.tolerance;
  return result;
}

}  // namespace afsmc::plants::remus100
