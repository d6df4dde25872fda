#pragma once

#include <cmath>
#include <limits>
#include <numbers>

#include "afsmc/math/angle.hpp"
#include "afsmc/parameter_error.hpp"

namespace afsmc {

//! What a channel's run is measured against: a step from y0 to a reference (the final value of a
//! reference signal).
struct ChannelMetricsConfig {
  double y0 = 0.0;         //!< initial output [m] or [rad] (e.g. depth 0 m, heading 0 rad)
  double reference = 0.0;  //!< constant reference z_d [m] or ψ_d [rad]
  double duration = 0.0;   //!< run length > 0 [s]; the steady-state window is its last 10 %
  double band = 0.02;  //!< settling band > 0: fraction of |reference − y0|; if that step is 0, an
                       //!< absolute band in the output's unit
  bool angle = false;  //!< errors and the step through the smallest signed angle ssa
  double u_limit = 0.0;  //!< actuator amplitude limit > 0 [rad] (+∞: no limit); |u| counts as
                         //!< saturated when |u| >= u_limit·(1 − 1e-9)
  double chatter_cutoff_hz = 1.0;  //!< cutoff of the chattering index's high-pass > 0 [Hz]

  //! Throws ParameterError naming the offending member.
  void validate() const {
    require_finite(y0, "y0");
    require_finite(reference, "reference");
    require_positive(duration, "duration");
    require_positive(band, "band");
    require(!std::isnan(u_limit) && u_limit > 0.0, "u_limit", "must be > 0 (or +inf)");
    require_positive(chatter_cutoff_hz, "chatter_cutoff_hz");
  }
};

//! A channel's figures of merit over a run. Times are measured from the first update's t (the
//! instant the step is applied). NaN marks a figure that does not exist for the run.
struct ChannelMetricsResult {
  double iae = 0.0;   //!< ∫|e|dt, e = reference − y (ssa for angles) [unit·s]
  double itae = 0.0;  //!< ∫t|e|dt [unit·s²]
  //! Largest excursion beyond the reference in the direction of the step, as a fraction of
  //! |reference − y0| (0 if never beyond); NaN if the step is 0.
  double overshoot = 0.0;
  double rise_time = 0.0;  //!< from 10 % to 90 % of the step [s]; NaN if 90 % never reached
  //! Time after which |e| stays within the band until the end ("entered and never left") [s];
  //! NaN if the last sample lies outside the band.
  double settling_time = 0.0;
  double steady_state_error = 0.0;      //!< time-mean of e (signed) over the last 10 % [unit]
  double steady_state_abs_error = 0.0;  //!< max |e| over the last 10 % [unit]
  double control_effort = 0.0;          //!< ∫u²dt [rad²·s]
  double total_variation_rate = 0.0;    //!< Σ|u_k − u_{k−1}| / elapsed time [rad/s]
  double saturation_fraction = 0.0;     //!< fraction of the elapsed time with |u| at its limit
  //! Chattering index: mean power of u above the cutoff (chatter_cutoff_hz, 1 Hz by default),
  //! i.e. the time-mean of the square of u through a 2nd-order Butterworth high-pass [rad²];
  //! 0 when the cutoff is at or above the Nyquist frequency of the updates.
  double high_frequency_power = 0.0;
  double samples = 0.0;  //!< number of updates
};

//! Online per-channel metrics of a step response, updated at every control period by the
//! simulator: O(1) memory, no allocation in `update`, independent of the logging period.
//!
//! Sampling semantics: the sample (y, u) taken at t is held over [t, t + dt) for the integrals
//! (rectangle rule), the steady-state mean and the saturation fraction. Threshold crossings
//! (10 %, 90 % of the step; entering the settling band) are located by linear interpolation
//! between consecutive samples, since y is a continuous physical output. The steady-state window
//! is [t_first + 0.9·duration, ∞): the mean weights each held sample by its overlap with the
//! window, the maximum takes the samples whose hold interval lies mostly inside it. A NaN sample
//! propagates into the integrals.
class ChannelMetrics {
 public:
  explicit ChannelMetrics(const ChannelMetricsConfig& config) : config_(config) {
    config_.validate();
    step_ = difference(config_.reference, config_.y0);
    band_abs_ = step_ != 0.0 ? config_.band * std::abs(step_) : config_.band;
    direction_ = step_ > 0.0 ? 1.0 : -1.0;
  }

  [[nodiscard]] const ChannelMetricsConfig& config() const noexcept { return config_; }

  //! Records the sample taken at t [s], held over dt > 0 [s]: y the output [m] or [rad], u the
  //! actual actuator deflection [rad], for the constant reference of the config.
  void update(double t, double dt, double y, double u) noexcept {
    update(t, dt, y, config_.reference, u);
  }

  //! The same against the reference r(t) of this sample (a reference signal): the errors are
  //! r(t) − y; the step figures (overshoot, rise, settling band) stay those of the step from y0 to
  //! config().reference, the reference's value at the end of the run.
  void update(double t, double dt, double y, double reference, double u) noexcept {
    if (samples_ == 0) t_first_ = t;
    const double tau = t - t_first_;
    const double e = difference(reference, y);
    const double abs_e = std::abs(e);

    iae_ += abs_e * dt;
    itae_ += tau * abs_e * dt;
    control_effort_ += u * u * dt;
    elapsed_ += dt;
    if (std::abs(u) >= config_.u_limit * (1.0 - 1e-9)) saturated_time_ += dt;
    if (samples_ > 0) variation_ += std::abs(u - u_prev_);
    high_pass(u, dt);

    if (step_ != 0.0) {
      max_excursion_ = std::fmax(max_excursion_, -direction_ * e);
      const double progress = 1.0 - e / step_;
      if (std::isnan(t10_)) t10_ = crossing(0.1, progress, tau);
      if (std::isnan(t90_)) t90_ = crossing(0.9, progress, tau);
      progress_prev_ = progress;
    }

    const bool inside = abs_e <= band_abs_;
    if (inside && !inside_prev_) {
      // Entered the band: at the first sample, or between the previous sample and this one.
      settling_time_ =
          abs_e_prev_ > band_abs_ && samples_ > 0
              ? tau_prev_ + (abs_e_prev_ - band_abs_) / (abs_e_prev_ - abs_e) * (tau - tau_prev_)
              : tau;
    }
    inside_prev_ = inside;

    const double window_start = 0.9 * config_.duration;
    const double overlap = tau + dt - std::fmax(tau, window_start);
    if (overlap > 0.0) {
      ss_weighted_sum_ += e * overlap;
      ss_weight_ += overlap;
    }
    if (tau + 0.5 * dt >= window_start) ss_max_abs_ = std::fmax(ss_max_abs_, abs_e);

    tau_prev_ = tau;
    abs_e_prev_ = abs_e;
    u_prev_ = u;
    ++samples_;
  }

  //! The metrics of the samples recorded so far.
  [[nodiscard]] ChannelMetricsResult result() const noexcept {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    ChannelMetricsResult r;
    r.iae = iae_;
    r.itae = itae_;
    r.overshoot = step_ != 0.0 ? std::fmax(max_excursion_, 0.0) / std::abs(step_) : kNaN;
    r.rise_time = step_ != 0.0 && !std::isnan(t90_) ? t90_ - t10_ : kNaN;
    r.settling_time = samples_ > 0 && inside_prev_ ? settling_time_ : kNaN;
    r.steady_state_error = ss_weight_ > 0.0 ? ss_weighted_sum_ / ss_weight_ : kNaN;
    r.steady_state_abs_error = ss_weight_ > 0.0 ? ss_max_abs_ : kNaN;
    r.control_effort = control_effort_;
    r.total_variation_rate = elapsed_ > 0.0 ? variation_ / elapsed_ : kNaN;
    r.saturation_fraction = elapsed_ > 0.0 ? saturated_time_ / elapsed_ : kNaN;
    r.high_frequency_power = elapsed_ > 0.0 ? hf_energy_ / elapsed_ : kNaN;
    r.samples = static_cast<double>(samples_);
    return r;
  }

 private:
  //! One sample through the high-pass filter, bilinear transform of the 2nd-order Butterworth
  //! with pre-warped cutoff, set up at the first sample (whose value primes the filter so that
  //! the initial level is not counted as a step) for the update period dt.
  void high_pass(double u, double dt) noexcept {
    if (samples_ == 0) {
      const double k = std::tan(std::numbers::pi * config_.chatter_cutoff_hz * dt);
      hf_active_ = std::isfinite(k) && k > 0.0 && config_.chatter_cutoff_hz * dt < 0.5;
      if (hf_active_) {
        const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
        hf_b0_ = norm;
        hf_a1_ = 2.0 * (k * k - 1.0) * norm;
        hf_a2_ = (1.0 - std::numbers::sqrt2 * k + k * k) * norm;
      }
      hf_x1_ = hf_x2_ = u;
    }
    if (!hf_active_) return;
    const double y = hf_b0_ * (u - 2.0 * hf_x1_ + hf_x2_) - hf_a1_ * hf_y1_ - hf_a2_ * hf_y2_;
    hf_x2_ = hf_x1_;
    hf_x1_ = u;
    hf_y2_ = hf_y1_;
    hf_y1_ = y;
    hf_energy_ += y * y * dt;
  }

  //! reference − y, through ssa for angles.
  [[nodiscard]] double difference(double reference, double y) const noexcept {
    return config_.angle ? ssa(reference - y) : reference - y;
  }

  //! The time at which the progress first reaches `level`, interpolated from the previous
  //! sample; NaN while it has not.
  [[nodiscard]] double crossing(double level, double progress, double tau) const noexcept {
    if (!(progress >= level)) return std::numeric_limits<double>::quiet_NaN();
    if (samples_ == 0 || !(progress_prev_ < level)) return tau;
    return tau_prev_ + (level - progress_prev_) / (progress - progress_prev_) * (tau - tau_prev_);
  }

  ChannelMetricsConfig config_;
  double step_ = 0.0;       // reference − y0 (ssa for angles)
  double band_abs_ = 0.0;   // settling band in the output's unit
  double direction_ = 1.0;  // sign of the step

  long long samples_ = 0;
  double t_first_ = 0.0;
  double iae_ = 0.0, itae_ = 0.0, control_effort_ = 0.0;
  double elapsed_ = 0.0, saturated_time_ = 0.0, variation_ = 0.0;
  double max_excursion_ = -std::numeric_limits<double>::infinity();
  double t10_ = std::numeric_limits<double>::quiet_NaN();
  double t90_ = std::numeric_limits<double>::quiet_NaN();
  double settling_time_ = std::numeric_limits<double>::quiet_NaN();
  double ss_weighted_sum_ = 0.0, ss_weight_ = 0.0, ss_max_abs_ = 0.0;

  double tau_prev_ = 0.0, abs_e_prev_ = 0.0, progress_prev_ = 0.0, u_prev_ = 0.0;
  bool hf_active_ = false;
  double hf_b0_ = 0.0, hf_a1_ = 0.0, hf_a2_ = 0.0;
  double hf_x1_ = 0.0, hf_x2_ = 0.0, hf_y1_ = 0.0, hf_y2_ = 0.0, hf_energy_ = 0.0;
  bool inside_prev_ = false;
};

}  // namespace afsmc
