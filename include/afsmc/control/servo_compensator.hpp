#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "afsmc/parameter_error.hpp"

namespace afsmc {

//! What an autopilot assumes of a channel's servo, to carry its design through it: the servo
//! model T·δ̇ = δ_c − δ, the command filter's natural frequency ω_f and the gain k_δ with which
//! the servo's position is driven onto the filtered virtual control.
struct ServoCompensatorParameters {
  double time_constant = 0.0;      //!< T > 0 of the servo model [s]
  double filter_frequency = 40.0;  //!< ω_f > 0 of the command filter [rad/s]
  double tracking_gain = 1.0;      //!< k_δ > 0 [1/s]
  double limit = 0.0;              //!< |δ| ≤ this > 0: the filter's magnitude limit [rad]
  double rate_limit = 0.0;         //!< the filter's rate limit R ≥ 0 [rad/s]; 0 = none

  //! Throws ParameterError naming the offending parameter.
  void validate() const {
    require(time_constant > 0.0 && std::isfinite(time_constant), "time_constant", "must be > 0");
    require(filter_frequency > 0.0 && std::isfinite(filter_frequency), "filter_frequency",
            "must be > 0");
    require(tracking_gain > 0.0 && std::isfinite(tracking_gain), "tracking_gain", "must be > 0");
    require(limit > 0.0, "limit", "must be > 0");
    require(rate_limit >= 0.0 && std::isfinite(rate_limit), "rate_limit", "must be >= 0");
  }
};

//! Actuator-augmented backstepping's last link, for one channel (docs/control.md, "Through the
//! servo"). The law's output δ* is the virtual control of the chain so far; the servo state δ
//! (its encoder) is one more link, T·δ̇ = δ_c − δ. δ* passes through a critically damped
//! second-order command filter with magnitude and rate limits (Farrell, Polycarpou, Sharma & Dong
//! 2009, with ζ = 1),
//!   ẍ_f = 2·ω_f·(sat_R(ω_f/2·(sat_M(δ*) − x_f)) − ẋ_f),   sat_M at ±limit, sat_R at ±rate_limit,
//! which gives δ*'s filtered value x_f and its rate ẋ_f without differentiating the law, and
//! the command makes the servo model's error s_δ = δ − x_f decay at k_δ:
//!   δ_c = δ + T·(ẋ_f − k_δ·(δ − x_f))   ⇒   ṡ_δ = −k_δ·s_δ on the model.
//! In its linear range the filter is ẍ_f = ω_f²·(sat_M(δ*) − x_f) − 2·ω_f·ẋ_f, discretized exactly
//! at the control period (δ* held over it); a period that starts rate-saturated is integrated
//! exactly with the saturation held, ẋ_f relaxing to ±R at 2·ω_f. x_f is then clamped to ±limit
//! (its rate zeroed there). A value type; step() allocates nothing.
class ServoCompensator {
 public:
  //! Throws ParameterError (see ServoCompensatorParameters::validate; "Ts" when not > 0).
  ServoCompensator(const ServoCompensatorParameters& p, double Ts) : p_(p), Ts_(Ts) {
    p.validate();
    require(Ts > 0.0 && std::isfinite(Ts), "Ts", "must be > 0");
    const double w = p.filter_frequency;
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();  // [x, ẋ, δ*]: δ* held
    a(0, 1) = 1.0;
    a(1, 0) = -w * w;
    a(1, 1) = -2.0 * w;
    a(1, 2) = w * w;
    const Eigen::Matrix3d e = (a * Ts).exp();
    Phi_ = e.topLeftCorner<2, 2>();
    Gamma_ = e.block<2, 1>(0, 2);
  }

  //! Starts the filter at the servo's position δ0, at rest.
  void reset(double delta0) noexcept { x_ = {delta0, 0.0}; }

  //! The servo command for [t_k, t_k + Ts) from the law's δ* and the servo's position δ at t_k.
  [[nodiscard]] double step(double delta_star, double delta) noexcept {
    if (!started_) {
      reset(delta);
      started_ = true;
    }
    const double u = std::clamp(delta_star, -p_.limit, p_.limit);
    const double w = p_.filter_frequency;
    const double wanted = 0.5 * w * (u - x_[0]);  // the rate the filter's linear range asks for
    if (p_.rate_limit > 0.0 && std::abs(wanted) > p_.rate_limit) {
      // ẍ = 2ω·(±R − ẋ) over the period: ẋ relaxes to ±R.
      const double R = std::copysign(p_.rate_limit, wanted);
      const double decay = std::exp(-2.0 * w * Ts_);
      x_[0] += R * Ts_ + (x_[1] - R) * (1.0 - decay) / (2.0 * w);
      x_[1] = R + (x_[1] - R) * decay;
    } else {
      x_ = Phi_ * x_ + Gamma_ * u;
    }
    if (std::abs(x_[0]) > p_.limit) x_ = {std::copysign(p_.limit, x_[0]), 0.0};
    return delta + p_.time_constant * (x_[1] - p_.tracking_gain * (delta - x_[0]));
  }

  //! The filtered virtual control x_f and its rate ẋ_f after the last step.
  [[nodiscard]] double filtered() const noexcept { return x_[0]; }
  [[nodiscard]] double filtered_rate() const noexcept { return x_[1]; }
  [[nodiscard]] const ServoCompensatorParameters& parameters() const noexcept { return p_; }

 private:
  ServoCompensatorParameters p_;
  double Ts_;
  Eigen::Matrix2d Phi_ = Eigen::Matrix2d::Identity();
  Eigen::Vector2d Gamma_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d x_ = Eigen::Vector2d::Zero();
  bool started_ = false;
};

}  // namespace afsmc
