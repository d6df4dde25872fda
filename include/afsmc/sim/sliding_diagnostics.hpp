#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "afsmc/parameter_error.hpp"

namespace afsmc::sim {

//! What a channel's law did at one control period, for the sliding and Lyapunov diagnostics.
struct SlidingSample {
  double s = std::numeric_limits<double>::quiet_NaN();  //!< the sliding variable it was given
  //! κ̂ used at the sample, for adaptive laws [unit of the actuator]; NaN for the others
  double kappa = std::numeric_limits<double>::quiet_NaN();
  bool clipped = false;  //!< the command was cut to the actuator limit (u ≠ u_unsaturated)
};

//! How a channel's sliding variable is judged: the band |s| ≤ Φ that counts as "sliding" (the
//! law's boundary layer where it has one, else a stated band) and the unit of s.
struct SlidingSpec {
  double band = 0.05;       //!< Φ > 0 [unit of s]
  std::string band_source;  //!< "boundary_layer", "dead_zone" or "default"
  std::string unit = "1";   //!< SI unit of s, e.g. "rad/s"
};

//! A channel's sliding and Lyapunov figures over a run. NaN marks what does not exist for it.
struct SlidingDiagnosticsResult {
  double band = 0;  //!< Φ [unit of s]
  //! First time |s| ≤ Φ, from the first sample [s]; NaN if never.
  double reaching_time = std::numeric_limits<double>::quiet_NaN();
  //! Of the time after reaching, the fraction with |s| ≤ Φ; NaN if never reached.
  double fraction_in_band = std::numeric_limits<double>::quiet_NaN();
  //! Fraction of the control periods whose command was cut to the actuator limit: where the
  //! Lyapunov argument of Eqs. (57)–(58), made for the unsaturated law, does not apply.
  double saturated_fraction = std::numeric_limits<double>::quiet_NaN();
  //! V_s = ½s², the part of Eq. (57) a run can measure (its adaptive terms need the ideal
  //! parameters b*, κ*, which no run knows) [(unit of s)²]: at the last sample, and its largest
  //! value after reaching (NaN if never reached).
  double v_final = std::numeric_limits<double>::quiet_NaN();
  double v_max_after_reaching = std::numeric_limits<double>::quiet_NaN();
  // (The fractions of the periods in which V_s rose, overall and outside the band, were dropped:
  // ≈ 0.5 and ≈ 0.4 in healthy and broken runs alike, they told nothing; the warnings do.)
  //! κ̂ at the last sample, and its mean growth rate over the last 10 % of the run [unit of the
  //! actuator, per s]; NaN for laws without κ̂.
  double kappa_final = std::numeric_limits<double>::quiet_NaN();
  double kappa_growth_rate = std::numeric_limits<double>::quiet_NaN();
  double samples = 0;  //!< control periods recorded
};

//! Online sliding and Lyapunov diagnostics of one channel, updated every control period by the
//! loop: O(1) memory, no allocation in `update`. A sample's s is held over its period [t, t+dt)
//! for the time fractions; crossings are taken at the samples (a controller sees nothing else).
class SlidingDiagnostics {
 public:
  //! `duration` > 0: the run's length [s] (its last 10 % is the κ̂ growth window).
  SlidingDiagnostics(double band, double duration) : band_(band), duration_(duration) {
    require_positive(band, "band");
    require_positive(duration, "duration");
  }

  void update(double t, double dt, const SlidingSample& x) noexcept {
    if (samples_ == 0) t_first_ = t;
    const double tau = t - t_first_;
    const double abs_s = std::abs(x.s);
    const bool inside = abs_s <= band_;
    const double v = 0.5 * x.s * x.s;
    if (inside && std::isnan(reaching_time_)) reaching_time_ = tau;
    if (!std::isnan(reaching_time_)) {
      after_reaching_ += dt;
      in_band_ += inside ? dt : 0.0;
      v_max_after_ = std::fmax(v_max_after_, v);
    }
    clipped_ += x.clipped ? 1 : 0;
    if (!window_started_ && tau >= 0.9 * duration_) {
      window_started_ = true;
      kappa_window_start_ = x.kappa;
      tau_window_start_ = tau;
    }
    kappa_last_ = x.kappa;
    tau_last_ = tau;
    v_prev_ = v;
    ++samples_;
  }

  [[nodiscard]] SlidingDiagnosticsResult result() const noexcept {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    SlidingDiagnosticsResult r;
    r.band = band_;
    r.samples = static_cast<double>(samples_);
    if (samples_ == 0) return r;
    const auto n = static_cast<double>(samples_);
    r.reaching_time = reaching_time_;
    r.fraction_in_band = after_reaching_ > 0.0 ? in_band_ / after_reaching_ : kNaN;
    r.saturated_fraction = static_cast<double>(clipped_) / n;
    r.v_final = v_prev_;
    r.v_max_after_reaching = std::isnan(reaching_time_) ? kNaN : v_max_after_;
    r.kappa_final = kappa_last_;
    r.kappa_growth_rate = tau_last_ > tau_window_start_ ? (kappa_last_ - kappa_window_start_) /
                                                              (tau_last_ - tau_window_start_)
                                                        : kNaN;
    return r;
  }

 private:
  double band_;
  double duration_;
  long long samples_ = 0;
  double t_first_ = 0.0;
  double reaching_time_ = std::numeric_limits<double>::quiet_NaN();
  double after_reaching_ = 0.0, in_band_ = 0.0;
  double v_prev_ = 0.0, v_max_after_ = 0.0;
  long long clipped_ = 0;
  bool window_started_ = false;
  double kappa_window_start_ = std::numeric_limits<double>::quiet_NaN();
  double tau_window_start_ = std::numeric_limits<double>::quiet_NaN();
  double kappa_last_ = std::numeric_limits<double>::quiet_NaN();
  double tau_last_ = 0.0;
};

//! What the sliding and Lyapunov figures of a run say is wrong, in words (empty for a healthy
//! run): the command cut to the limit more than half the time (where the Lyapunov argument of
//! Eqs. (57)–(58) does not hold), κ̂ still growing (by more than 5 % of its final value over the
//! last 10 % of a run of `duration` s).
[[nodiscard]] inline std::vector<std::string> sliding_warnings(const SlidingDiagnosticsResult& d,
                                                               double duration) {
  std::vector<std::string> w;
  const auto percent = [](double f) { return std::to_string(std::lround(100.0 * f)) + " %"; };
  if (d.saturated_fraction > 0.5)
    w.emplace_back("the command was cut to the actuator's limit in " +
                   percent(d.saturated_fraction) +
                   " of the control periods: the Lyapunov argument (Eqs. (57)-(58)) does not hold "
                   "there");
  if (std::isfinite(d.kappa_growth_rate) && std::isfinite(d.kappa_final) &&
      d.kappa_growth_rate * 0.1 * duration > 0.05 * std::abs(d.kappa_final) &&
      d.kappa_growth_rate > 0.0)
    w.push_back(
        "κ̂ still growing: by " +
        percent(d.kappa_growth_rate * 0.1 * duration / std::max(std::abs(d.kappa_final), 1e-300)) +
        " of its final value over the last 10 % of the run");
  return w;
}

}  // namespace afsmc::sim
