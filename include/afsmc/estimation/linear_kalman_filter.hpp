#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "afsmc/math/angle.hpp"
#include "afsmc/parameter_error.hpp"

namespace afsmc::estimation {

//! A continuous-time linear model with M directly measured states, for a Kalman filter:
//!   ẋ = A·x + B·u + c + w,   E[w(t)·w(τ)ᵀ] = Q·δ(t − τ),
//!   y_i = x[measured[i]] + v_i,   E[v_i²] = R[i],
//! u a scalar input held (ZOH) over a sample, c a known constant drift (a trim term), Q the
//! spectral density of the process noise. An `angle` measurement's innovation is wrapped (ssa).
template <int N, int M>
struct LinearModel {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  Matrix A = Matrix::Zero();
  Vector B = Vector::Zero();
  Vector c = Vector::Zero();
  Matrix Q = Matrix::Zero();
  std::array<int, M> measured{};
  std::array<double, M> R{};
  std::array<bool, M> angle{};
};

//! The discrete Kalman filter of a LinearModel sampled every Ts with its input held: the model
//! discretized exactly (Van Loan 1978: Φ = e^(A·Ts), Γ = ∫₀^Ts e^(A·τ)dτ·[B c], Q_d =
//! ∫₀^Ts e^(A·τ)·Q·e^(Aᵀ·τ)dτ, from the exponentials of two block matrices), then per sample
//!   predict:  x⁻ = Φ·x + Γ_B·u + Γ_c,   P⁻ = Φ·P·Φᵀ + Q_d,
//!   update, one measurement at a time (exact for independent noises, and a sensor that has no
//!   fresh sample is simply not used):  S = h·P·hᵀ + R_i,  K = P·hᵀ/S,  x += K·(y_i − x_j),
//!   P = (I − K·h)·P·(I − K·h)ᵀ + K·R_i·Kᵀ  (Joseph form), h the unit row of state j =
//!   measured[i]. The Joseph form keeps P symmetric positive where the cheaper P −= S·K·Kᵀ does
//!   not: on the heading filter (ψ without process noise, an unstable yaw pole) that downdate
//!   lost positiveness within a 200 s run and the filter diverged.
//! Fixed-size Eigen throughout: predict and update allocate nothing.
template <int N, int M>
class LinearKalmanFilter {
 public:
  using Model = LinearModel<N, M>;
  using Vector = typename Model::Vector;
  using Matrix = typename Model::Matrix;

  //! Throws ParameterError ("Ts", "R", "Q") for a non-positive period, a variance not > 0 or a
  //! process noise not symmetric positive semi-definite.
  LinearKalmanFilter(const Model& m, double Ts) : measured_(m.measured), R_(m.R), angle_(m.angle) {
    require(Ts > 0.0 && std::isfinite(Ts), "Ts", "must be > 0");
    for (double r : m.R)
      require(r > 0.0 && std::isfinite(r), "R", "every measurement variance must be > 0");
    require(m.Q.isApprox(m.Q.transpose()) && m.Q.ldlt().isPositive(), "Q",
            "the process noise must be symmetric positive semi-definite");
    // Van Loan: exp([−A Q; 0 Aᵀ]·Ts) = [· Φ⁻¹Q_d; 0 Φᵀ].
    constexpr Eigen::Index kLoan = 2 * static_cast<Eigen::Index>(N);
    Eigen::MatrixXd loan = Eigen::MatrixXd::Zero(kLoan, kLoan);
    loan.topLeftCorner(N, N) = -m.A * Ts;
    loan.topRightCorner(N, N) = m.Q * Ts;
    loan.bottomRightCorner(N, N) = m.A.transpose() * Ts;
    const Eigen::MatrixXd e = loan.exp();
    Phi_ = e.bottomRightCorner(N, N).transpose();
    Qd_ = Phi_ * e.topRightCorner(N, N);
    Qd_ = 0.5 * (Qd_ + Qd_.transpose()).eval();
    // exp([A [B c]; 0 0]·Ts) = [Φ Γ; 0 I].
    Eigen::MatrixXd input = Eigen::MatrixXd::Zero(N + 2, N + 2);
    input.topLeftCorner(N, N) = m.A * Ts;
    input.block(0, N, N, 1) = m.B * Ts;
    input.block(0, N + 1, N, 1) = m.c * Ts;
    const Eigen::MatrixXd g = input.exp();
    GammaB_ = g.block(0, N, N, 1);
    Gammac_ = g.block(0, N + 1, N, 1);
  }

  //! Starts from x̂ = x0 with covariance P0.
  void initialize(const Vector& x0, const Matrix& P0) noexcept {
    x_ = x0;
    P_ = P0;
  }

  //! One sample ahead with the input u held over it.
  void predict(double u) noexcept {
    x_ = Phi_ * x_ + GammaB_ * u + Gammac_;
    P_ = Phi_ * P_ * Phi_.transpose() + Qd_;
  }

  //! Corrects with measurement i's value y.
  void update(int i, double y) noexcept {
    const auto k = static_cast<std::size_t>(i);
    const int j = measured_[k];
    const double innovation = angle_[k] ? ssa(y - x_[j]) : y - x_[j];
    const double S = P_(j, j) + R_[k];
    const Vector K = P_.col(j) / S;
    x_ += K * innovation;
    Matrix I_KH = Matrix::Identity();
    I_KH.col(j) -= K;
    P_ = I_KH * P_ * I_KH.transpose() + R_[k] * K * K.transpose();
  }

  [[nodiscard]] const Vector& state() const noexcept { return x_; }
  //! R_i of measurement i.
  [[nodiscard]] double measurement_variance(int i) const noexcept {
    return R_[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] const Matrix& covariance() const noexcept { return P_; }
  [[nodiscard]] const Matrix& transition() const noexcept { return Phi_; }
  [[nodiscard]] const Matrix& process_noise() const noexcept { return Qd_; }
  [[nodiscard]] const Vector& input_gain() const noexcept { return GammaB_; }
  [[nodiscard]] const Vector& drift() const noexcept { return Gammac_; }

 private:
  std::array<int, M> measured_;
  std::array<double, M> R_;
  std::array<bool, M> angle_;
  Matrix Phi_ = Matrix::Identity();
  Matrix Qd_ = Matrix::Zero();
  Vector GammaB_ = Vector::Zero();
  Vector Gammac_ = Vector::Zero();
  Vector x_ = Vector::Zero();
  Matrix P_ = Matrix::Identity();
};

}  // namespace afsmc::estimation
