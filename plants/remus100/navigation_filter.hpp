#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "afsmc/estimation/linear_kalman_filter.hpp"
#include "afsmc/math/angle.hpp"
#include "afsmc/parameter_error.hpp"
#include "plants/remus100/navigation_config.hpp"
#include "plants/remus100/nomoto_model.hpp"
#include "plants/remus100/reduced_pitch_model.hpp"
#include "plants/remus100/reduced_yaw_model.hpp"
#include "plants/remus100/remus100.hpp"
#include "plants/remus100/remus100_coefficients.hpp"
#include "plants/remus100/sensor_noise.hpp"

namespace afsmc::plants::remus100 {

//! The REMUS navigation stage (a sim::Estimator of Vehicle, docs/control.md "Navigation"): from
//! the sensors' readings z, θ, q, ψ, r and the fins' positions, what the depth and heading
//! autopilots fly on. A sensor's reading is used only at the periods it samples (`every`, in
//! control periods, as the [sensors] rates give it); in between the filter predicts.
//!  - pass_through: the readings themselves (no columns; a run is what it was without the seam).
//!  - complementary: per attitude angle a ∈ {θ, ψ} with gyro g ∈ {q, r}, â ← â + Ts·g_m, then
//!    at an AHRS sample â ← â + k·(a_m − â), k = Ts_a/(τ_a + Ts_a) (ψ's innovation wrapped): the
//!    AHRS below 1/τ_a, the integrated gyro above. Rates: ĝ ← ĝ + Ts_g/(τ_g + Ts_g)·(g_m − ĝ).
//!    Depth: ẑ ← ẑ + Ts·(−u0·sin θ̂ + b̂), then at a depth sample e = z_m − ẑ, ẑ += 2ω·Ts_z·e,
//!    b̂ += ω²·Ts_z·e (ω = 1/τ_z: a critically damped second-order filter; b̂ takes the heave and
//!    angle of attack the kinematics miss, so a hold has no offset).
//!  - kalman: two linear Kalman filters (estimation::LinearKalmanFilter) on the nominal reduced
//!    models the laws are designed on, each with a disturbance state:
//!      depth–pitch, Eq. (71) linearized at θ = q = 0:  ż = −u0·θ + d_z,  θ̇ = q,
//!        q̇ = f5(0, 0) + ∂f5/∂θ·θ + ∂f5/∂q·q + g52·δs + d_q;
//!      heading, the Nomoto model:  ψ̇ = r,  ṙ = (K·δr − r)/T + d_r;
//!    d_z, d_q, d_r random walks; white noise on q̇ and ṙ. The input over a period is the mean of
//!    the fin positions at its ends (the encoders'). Every state starts at its reading (the
//!    disturbances at 0) with the variance of its reading (of 0.1 m/s and 0.05 rad/s² for them).
//! A value type; estimate() allocates nothing.
class NavigationFilter {
 public:
  using DepthFilter = estimation::LinearKalmanFilter<5, 3>;
  using HeadingFilter = estimation::LinearKalmanFilter<3, 2>;

  //! Pass-through.
  NavigationFilter() = default;

  //! `u0`: the design speed of the nominal models; `every`: per quantity z, θ, q, ψ, r, its
  //! sensor's sampling in control periods of Ts. Throws ParameterError naming the key of
  //! [estimator] at fault.
  NavigationFilter(const NavigationConfig& c, const Remus100Coefficients& nominal, double u0,
                   const std::array<int, 5>& every, double Ts)
      : kind_(c.kind), every_(every), Ts_(Ts), u0_(u0) {
    require_positive(Ts, "Ts");
    if (kind_ == NavigationKind::complementary) set_complementary(c.complementary);
    if (kind_ == NavigationKind::kalman) set_kalman(c.kalman, nominal);
  }

  [[nodiscard]] NavigationKind kind() const noexcept { return kind_; }

  //! The estimate the autopilots fly on at this control period.
  [[nodiscard]] Measurement estimate(const Measurement& m, const FinVector& fins) noexcept {
    switch (kind_) {
      case NavigationKind::pass_through:
        return m;
      case NavigationKind::complementary:
        complementary(m);
        break;
      case NavigationKind::kalman:
        kalman(m, fins);
        break;
    }
    ++period_;
    estimate_.delta_s = m.delta_s;  // the encoders: read, not estimated
    estimate_.delta_r = m.delta_r;
    return estimate_;
  }

  void columns(std::vector<std::string>& names) const {
    if (kind_ == NavigationKind::pass_through) return;
    for (const char* n : {"z_hat", "theta_hat", "q_hat", "psi_hat", "r_hat"})
      names.emplace_back(n);
    if (kind_ == NavigationKind::complementary) names.emplace_back("z_rate_bias_hat");
    if (kind_ == NavigationKind::kalman)
      for (const char* n : {"heave_hat", "pitch_disturbance_hat", "yaw_disturbance_hat"})
        names.emplace_back(n);
  }
  void log(double*& row) const noexcept {
    if (kind_ == NavigationKind::pass_through) return;
    for (double v : estimate_.as_array())
      *row++ = v;
    if (kind_ == NavigationKind::complementary) *row++ = z_rate_bias_;
    if (kind_ == NavigationKind::kalman) {
      *row++ = depth_->state()[3];
      *row++ = depth_->state()[4];
      *row++ = heading_->state()[2];
    }
  }

  //! The Kalman filters (none unless kind = kalman).
  [[nodiscard]] const std::optional<DepthFilter>& depth_filter() const noexcept { return depth_; }
  [[nodiscard]] const std::optional<HeadingFilter>& heading_filter() const noexcept {
    return heading_;
  }

 private:
  enum Quantity : std::size_t { z, theta, q, psi, r };

  [[nodiscard]] bool fresh(Quantity i) const noexcept { return period_ % every_[i] == 0; }
  [[nodiscard]] double sample_period(Quantity i) const noexcept { return every_[i] * Ts_; }

  void set_complementary(const ComplementaryConfig& c) {
    const double Ta = sample_period(theta), Tg = sample_period(q), Tz = sample_period(z);
    require(c.attitude_time_constant_s > 0.0, "complementary.attitude_time_constant_s",
            "must be > 0");
    require(c.rate_time_constant_s >= 0.0, "complementary.rate_time_constant_s", "must be >= 0");
    // The depth filter's discrete poles stay real and inside the unit circle for ω·Ts_z ≤ 0.5.
    require(c.depth_time_constant_s >= 2.0 * Tz, "complementary.depth_time_constant_s",
            "must be at least twice the depth sensor's sample period");
    k_attitude_ = Ta / (c.attitude_time_constant_s + Ta);
    k_rate_ = Tg / (c.rate_time_constant_s + Tg);
    const double w = 1.0 / c.depth_time_constant_s;
    k_depth_ = 2.0 * w * Tz;
    k_depth_rate_ = w * w * Tz;
  }

  void set_kalman(const KalmanConfig& c, const Remus100Coefficients& nominal) {
    const auto sq = [](double v) { return v * v; };
    const ReducedPitchModel pitch(nominal, u0_);
    constexpr double h = 1e-6;
    const double f0 = pitch.f5(0.0, 0.0);
    const double a_theta = (pitch.f5(h, 0.0) - pitch.f5(-h, 0.0)) / (2.0 * h);
    const double a_q = (pitch.f5(0.0, h) - pitch.f5(0.0, -h)) / (2.0 * h);
    estimation::LinearModel<5, 3> d;
    d.A(0, 1) = -u0_;
    d.A(0, 3) = 1.0;
    d.A(1, 2) = 1.0;
    d.A(2, 1) = a_theta;
    d.A(2, 2) = a_q;
    d.A(2, 4) = 1.0;
    d.B[2] = pitch.g52();
    d.c[2] = f0;
    d.Q.diagonal() << 0.0, 0.0, sq(deg2rad(c.q_process_deg_s_sqrt_s)), sq(c.heave_walk_mps_sqrt_s),
        sq(deg2rad(c.pitch_disturbance_walk_deg_s2_sqrt_s));
    d.measured = {0, 1, 2};
    d.R = {sq(c.z_m), sq(deg2rad(c.theta_deg)), sq(deg2rad(c.q_deg_s))};
    depth_.emplace(d, Ts_);

    const NomotoModel n = fit_nomoto(ReducedYawModel(nominal, u0_));
    estimation::LinearModel<3, 2> y;
    y.A(0, 1) = 1.0;
    y.A(1, 1) = -1.0 / n.T;
    y.A(1, 2) = 1.0;
    y.B[1] = n.input_gain();
    y.Q.diagonal() << 0.0, sq(deg2rad(c.r_process_deg_s_sqrt_s)),
        sq(deg2rad(c.yaw_disturbance_walk_deg_s2_sqrt_s));
    y.measured = {0, 1};
    y.R = {sq(deg2rad(c.psi_deg)), sq(deg2rad(c.r_deg_s))};
    y.angle = {true, false};
    heading_.emplace(y, Ts_);
  }

  void complementary(const Measurement& m) noexcept {
    if (period_ == 0) {
      estimate_ = m;
      return;
    }
    Measurement& e = estimate_;
    e.theta += Ts_ * m.q;
    e.psi += Ts_ * m.r;
    e.z += Ts_ * (-u0_ * std::sin(e.theta) + z_rate_bias_);
    if (fresh(theta)) {
      e.theta += k_attitude_ * (m.theta - e.theta);
      e.psi += k_attitude_ * ssa(m.psi - e.psi);
    }
    if (fresh(q)) {
      e.q += k_rate_ * (m.q - e.q);
      e.r += k_rate_ * (m.r - e.r);
    }
    if (fresh(z)) {
      const double innovation = m.z - e.z;
      e.z += k_depth_ * innovation;
      z_rate_bias_ += k_depth_rate_ * innovation;
    }
  }

  void kalman(const Measurement& m, const FinVector& fins) noexcept {
    if (period_ == 0) {
      DepthFilter::Vector xd;
      xd << m.z, m.theta, m.q, 0.0, 0.0;
      DepthFilter::Matrix Pd = DepthFilter::Matrix::Zero();
      Pd.diagonal() << variance(depth_, 0), variance(depth_, 1), variance(depth_, 2), 0.01, 0.0025;
      depth_->initialize(xd, Pd);
      HeadingFilter::Vector xh(m.psi, m.r, 0.0);
      HeadingFilter::Matrix Ph = HeadingFilter::Matrix::Zero();
      Ph.diagonal() << variance(heading_, 0), variance(heading_, 1), 0.0025;
      heading_->initialize(xh, Ph);
    } else {
      const FinVector u = 0.5 * (fins_ + fins);
      depth_->predict(u[FinIndex::stern]);
      heading_->predict(u[FinIndex::rudder]);
      if (fresh(z)) depth_->update(0, m.z);
      if (fresh(theta)) {
        depth_->update(1, m.theta);
        heading_->update(0, m.psi);
      }
      if (fresh(q)) {
        depth_->update(2, m.q);
        heading_->update(1, m.r);
      }
    }
    fins_ = fins;
    const auto& xd = depth_->state();
    const auto& xh = heading_->state();
    estimate_ = {xd[0], xd[1], xd[2], xh[0], xh[1]};
  }

  // The variance R_i a filter assumes for its measurement i (its initial uncertainty there).
  template <class F>
  static double variance(const std::optional<F>& f, int i) noexcept {
    return f->measurement_variance(i);
  }

  NavigationKind kind_ = NavigationKind::pass_through;
  std::array<int, 5> every_{1, 1, 1, 1, 1};
  double Ts_ = 0.01;
  double u0_ = 1.54;
  double k_attitude_ = 0, k_rate_ = 0, k_depth_ = 0, k_depth_rate_ = 0;
  double z_rate_bias_ = 0;
  std::optional<DepthFilter> depth_;
  std::optional<HeadingFilter> heading_;
  FinVector fins_ = FinVector::Zero();
  Measurement estimate_{};
  std::int64_t period_ = 0;
};

}  // namespace afsmc::plants::remus100
