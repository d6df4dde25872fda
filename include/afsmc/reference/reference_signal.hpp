#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "afsmc/parameter_error.hpp"
#include "afsmc/visit.hpp"

namespace afsmc {

//! A reference and the derivatives a law uses, at one instant.
struct ReferenceSample {
  double value = 0;         //!< r(t) [unit]
  double rate = 0;          //!< ṙ(t) [unit/s]
  double acceleration = 0;  //!< r̈(t) [unit/s²]
};

//! One set-point of a schedule or a knot of a profile.
struct SetPoint {
  double time = 0;   //!< [s]
  double value = 0;  //!< [unit]
};

//! r(t) = value.
struct ConstantReference {
  double value = 0;  //!< [unit]
};

//! initial for t < time, final for t >= time; rate and acceleration 0 everywhere (the jump is not
//! differentiated).
struct StepReference {
  double initial = 0;  //!< [unit]
  double final = 0;    //!< [unit]
  double time = 0;     //!< [s]
};

//! initial for t < start, then initial + rate·(t − start) until it reaches `final`, then final.
//! final may be ±inf (no end) but must lie in the direction of rate from initial; rate 0 =
//! constant. The rate is right-continuous: `rate` from t = start on, 0 from the instant final is
//! reached.
struct RampReference {
  double initial = 0;                                      //!< [unit]
  double rate = 0;                                         //!< [unit/s]
  double start = 0;                                        //!< [s]
  double final = std::numeric_limits<double>::infinity();  //!< [unit], may be ±inf
};

//! Rate- and acceleration-limited transitions (a reference prefilter, in closed form): starting
//! from `initial`, at each points[i].time a minimum-time transition to points[i].value begins, with
//! |rate| <= max_rate and |acceleration| <= max_accel (trapezoidal rate profile: accelerate, cruise
//! at max_rate, decelerate; triangular when the change is too small to reach max_rate). Value and
//! rate are continuous (C¹); acceleration is piecewise constant. Either limit may be +inf (inf
//! accel: a rate-limited ramp; both inf: steps). A shaped step is a schedule of one point.
//! Each transition starts and ends at rest; validate() requires it to end by the next point's time.
struct ScheduleReference {
  double initial = 0;                                          //!< value before points[0] [unit]
  std::vector<SetPoint> points;                                //!< times strictly increasing
  double max_rate = std::numeric_limits<double>::infinity();   //!< > 0 [unit/s], may be +inf
  double max_accel = std::numeric_limits<double>::infinity();  //!< > 0 [unit/s²], may be +inf
};

//! Piecewise linear through the points (times strictly increasing): the first value before the
//! first point, the last after the last; rate = the slope of the segment that contains t
//! (right-continuous at knots: 0 from the last knot on), acceleration 0.
struct ProfileReference {
  std::vector<SetPoint> points;  //!< at least one
};

//! The closed set of reference kinds.
using ReferenceSignal = std::variant<ConstantReference, StepReference, RampReference,
                                     ScheduleReference, ProfileReference>;

//! A closed time interval [begin, end] [s]; end may be +inf.
struct TimeInterval {
  double begin = 0;  //!< [s]
  double end = 0;    //!< [s]
};

namespace detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

//! The minimum-time rest-to-rest transition over a distance D >= 0: acceleration phase of t_acc,
//! cruise at peak_rate for t_cruise, deceleration of t_acc; d_acc = distance covered accelerating.
struct TransitionPlan {
  double t_acc = 0, t_cruise = 0, peak_rate = 0, d_acc = 0;
  [[nodiscard]] double duration() const noexcept { return 2.0 * t_acc + t_cruise; }
};

inline TransitionPlan plan_transition(double D, double v, double a) noexcept {
  if (!(D > 0.0) || (std::isinf(v) && std::isinf(a))) return {};  // no change, or a step
  if (std::isinf(a)) return {0.0, D / v, v, 0.0};                 // a ramp at max_rate
  if (D >= v * v / a) return {v / a, (D - v * v / a) / v, v, 0.5 * v * (v / a)};  // trapezoid
  const double peak = std::min(std::sqrt(D * a), v);  // triangle (always when v = inf)
  const double t_acc = std::sqrt(D / a);
  return {t_acc, 0.0, peak, 0.5 * peak * t_acc};
}

//! The transition from `from` to `to` that starts at t0, at time t >= t0. Monotone in t: each
//! phase's value is clamped between the phase's end values x1 (end of acceleration) and x2 (start
//! of deceleration), which absorbs the last-ulp mismatch between the phase formulas.
inline ReferenceSample sample_transition(double from, double to, double t0, double v, double a,
                                         double t) noexcept {
  const TransitionPlan p = plan_transition(std::abs(to - from), v, a);
  const double t_end = t0 + p.duration();
  if (t >= t_end) return {to, 0.0, 0.0};  // exactly the target from t_end on
  const double s = to >= from ? 1.0 : -1.0;
  const auto ahead = [s](double x, double y) { return s > 0 ? std::max(x, y) : std::min(x, y); };
  const auto behind = [s](double x, double y) { return s > 0 ? std::min(x, y) : std::max(x, y); };
  const double x1 = from + s * p.d_acc;
  const double x2 = ahead(x1, to - s * p.d_acc);
  const double tau = t - t0;      // since the start
  const double rest = t_end - t;  // until the end
  if (tau < p.t_acc) {
    return {from + s * std::min(0.5 * a * tau * tau, p.d_acc), s * std::min(a * tau, p.peak_rate),
            s * a};
  }
  if (rest <= p.t_acc || p.t_cruise == 0.0) {  // from the end: no cancellation near the target
    return {ahead(x1, to - s * std::min(0.5 * a * rest * rest, p.d_acc)),
            s * std::min(a * rest, p.peak_rate), -s * a};
  }
  return {ahead(x1, behind(from + s * (p.d_acc + p.peak_rate * (tau - p.t_acc)), x2)),
          s * p.peak_rate, 0.0};
}

inline std::string num(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

inline bool before(double t, const SetPoint& p) noexcept {
  return t < p.time;
}

//! Appends [begin, end], merged into the last interval when they touch or overlap.
inline void append(std::vector<TimeInterval>& out, double begin, double end) {
  if (!out.empty() && begin <= out.back().end) {
    out.back().end = std::max(out.back().end, end);
  } else {
    out.push_back({begin, end});
  }
}

//! Points finite, times strictly increasing.
inline void validate_points(const std::vector<SetPoint>& points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string name = "points[" + std::to_string(i) + "]";
    require_finite(points[i].time, name + ".time");
    require_finite(points[i].value, name + ".value");
    require(i == 0 || points[i].time > points[i - 1].time, name + ".time",
            "times must increase strictly: " + num(points[i].time) + " s after " +
                num(i == 0 ? 0.0 : points[i - 1].time) + " s");
  }
}

}  // namespace detail

//! The duration [s] of the minimum-time transition over |delta| with |rate| <= max_rate and
//! |acceleration| <= max_accel (either may be +inf): with D = |delta|, v = max_rate, a = max_accel,
//! 2v/a + (D − v²/a)/v if D >= v²/a, else 2√(D/a); D/v for a = inf; 0 for D = 0 or both inf.
[[nodiscard]] inline double transition_duration(double delta, double max_rate,
                                                double max_accel) noexcept {
  return detail::plan_transition(std::abs(delta), max_rate, max_accel).duration();
}

// --- sample: allocates nothing; O(log n) in the points -------------------------------------

[[nodiscard]] inline ReferenceSample sample(const ConstantReference& r, double) noexcept {
  return {r.value, 0.0, 0.0};
}
[[nodiscard]] inline ReferenceSample sample(const StepReference& r, double t) noexcept {
  return {t < r.time ? r.initial : r.final, 0.0, 0.0};
}
[[nodiscard]] inline ReferenceSample sample(const RampReference& r, double t) noexcept {
  if (!(t >= r.start) || r.rate == 0.0) return {r.initial, 0.0, 0.0};
  const double value = r.initial + r.rate * (t - r.start);
  if (r.rate > 0.0 ? value >= r.final : value <= r.final) return {r.final, 0.0, 0.0};
  return {value, r.rate, 0.0};
}
[[nodiscard]] inline ReferenceSample sample(const ScheduleReference& r, double t) noexcept {
  const auto next = std::upper_bound(r.points.begin(), r.points.end(), t, detail::before);
  if (next == r.points.begin()) return {r.initial, 0.0, 0.0};
  const auto current = std::prev(next);
  const double from = current == r.points.begin() ? r.initial : std::prev(current)->value;
  return detail::sample_transition(from, current->value, current->time, r.max_rate, r.max_accel, t);
}
//! NaN for an empty (invalid) profile.
[[nodiscard]] inline ReferenceSample sample(const ProfileReference& r, double t) noexcept {
  const auto& p = r.points;
  if (p.empty()) return {detail::kNaN, detail::kNaN, detail::kNaN};
  const auto next = std::upper_bound(p.begin(), p.end(), t, detail::before);
  if (next == p.begin()) return {p.front().value, 0.0, 0.0};
  if (next == p.end()) return {p.back().value, 0.0, 0.0};
  const SetPoint& k = *std::prev(next);
  const double slope = (next->value - k.value) / (next->time - k.time);
  return {k.value + slope * (t - k.time), slope, 0.0};
}
[[nodiscard]] inline ReferenceSample sample(const ReferenceSignal& r, double t) noexcept {
  return visit_noexcept(r, [t](const auto& kind) { return sample(kind, t); });
}

// --- initial_value (t = −∞) and final_value (t → +∞; ±inf for an endless ramp) -------------
// NaN for an empty (invalid) profile.

[[nodiscard]] inline double initial_value(const ConstantReference& r) noexcept {
  return r.value;
}
[[nodiscard]] inline double initial_value(const StepReference& r) noexcept {
  return r.initial;
}
[[nodiscard]] inline double initial_value(const RampReference& r) noexcept {
  return r.initial;
}
[[nodiscard]] inline double initial_value(const ScheduleReference& r) noexcept {
  return r.initial;
}
[[nodiscard]] inline double initial_value(const ProfileReference& r) noexcept {
  return r.points.empty() ? detail::kNaN : r.points.front().value;
}
[[nodiscard]] inline double initial_value(const ReferenceSignal& r) noexcept {
  return visit_noexcept(r, [](const auto& kind) { return initial_value(kind); });
}

[[nodiscard]] inline double final_value(const ConstantReference& r) noexcept {
  return r.value;
}
[[nodiscard]] inline double final_value(const StepReference& r) noexcept {
  return r.final;
}
[[nodiscard]] inline double final_value(const RampReference& r) noexcept {
  return r.rate == 0.0 ? r.initial : r.final;
}
[[nodiscard]] inline double final_value(const ScheduleReference& r) noexcept {
  return r.points.empty() ? r.initial : r.points.back().value;
}
[[nodiscard]] inline double final_value(const ProfileReference& r) noexcept {
  return r.points.empty() ? detail::kNaN : r.points.back().value;
}
[[nodiscard]] inline double final_value(const ReferenceSignal& r) noexcept {
  return visit_noexcept(r, [](const auto& kind) { return final_value(kind); });
}

// --- transitions: when the reference moves, in time order, touching intervals merged ---------

//! None.
[[nodiscard]] inline std::vector<TimeInterval> transitions(const ConstantReference&) {
  return {};
}
//! [time, time]; none if initial == final.
[[nodiscard]] inline std::vector<TimeInterval> transitions(const StepReference& r) {
  if (r.initial == r.final) return {};
  return {{r.time, r.time}};
}
//! [start, end], end = +inf without a finite final; none if rate = 0 or final == initial.
[[nodiscard]] inline std::vector<TimeInterval> transitions(const RampReference& r) {
  if (r.rate == 0.0 || r.final == r.initial) return {};
  const double end = std::isinf(r.final) ? detail::kInf : r.start + (r.final - r.initial) / r.rate;
  return {{r.start, end}};
}
//! Each transition [t_i, t_i + duration_i]; none where the value does not change.
[[nodiscard]] inline std::vector<TimeInterval> transitions(const ScheduleReference& r) {
  std::vector<TimeInterval> out;
  double from = r.initial;
  for (const SetPoint& p : r.points) {
    if (p.value != from) {
      detail::append(out, p.time,
                     p.time + transition_duration(p.value - from, r.max_rate, r.max_accel));
    }
    from = p.value;
  }
  return out;
}
//! The maximal runs of consecutive non-flat segments.
[[nodiscard]] inline std::vector<TimeInterval> transitions(const ProfileReference& r) {
  std::vector<TimeInterval> out;
  for (std::size_t k = 1; k < r.points.size(); ++k) {
    const SetPoint &a = r.points[k - 1], &b = r.points[k];
    if (a.value != b.value) detail::append(out, a.time, b.time);
  }
  return out;
}
[[nodiscard]] inline std::vector<TimeInterval> transitions(const ReferenceSignal& r) {
  return std::visit([](const auto& kind) { return transitions(kind); }, r);
}

// --- validate: throws ParameterError naming the offending member --------------------------

inline void validate(const ConstantReference& r) {
  require_finite(r.value, "value");
}
inline void validate(const StepReference& r) {
  require_finite(r.initial, "initial");
  require_finite(r.final, "final");
  require_finite(r.time, "time");
}
inline void validate(const RampReference& r) {
  require_finite(r.initial, "initial");
  require_finite(r.rate, "rate");
  require_finite(r.start, "start");
  require(!std::isnan(r.final), "final", "must not be NaN (+-inf = no end)");
  require(r.rate == 0.0 || (r.rate > 0.0 ? r.final >= r.initial : r.final <= r.initial), "final",
          "final = " + detail::num(r.final) + " lies on the wrong side of initial = " +
              detail::num(r.initial) + " for rate = " + detail::num(r.rate));
}
inline void validate(const ScheduleReference& r) {
  require_finite(r.initial, "initial");
  require(r.max_rate > 0.0, "max_rate", "must be > 0 (or +inf), got " + detail::num(r.max_rate));
  require(r.max_accel > 0.0, "max_accel", "must be > 0 (or +inf), got " + detail::num(r.max_accel));
  detail::validate_points(r.points);
  double from = r.initial;
  for (std::size_t i = 0; i + 1 < r.points.size(); ++i) {
    const SetPoint &p = r.points[i], &next = r.points[i + 1];
    const double duration = transition_duration(p.value - from, r.max_rate, r.max_accel);
    const double end = p.time + duration;
    require(end <= next.time, "points[" + std::to_string(i + 1) + "].time",
            "the transition to points[" + std::to_string(i) + "].value (" + detail::num(from) +
                " -> " + detail::num(p.value) + ", " + detail::num(duration) + " s) ends at " +
                detail::num(end) + " s, overlapping this point's time " + detail::num(next.time) +
                " s by " + detail::num(end - next.time) +
                " s: raise max_rate/max_accel or space the points");
    from = p.value;
  }
}
inline void validate(const ProfileReference& r) {
  require(!r.points.empty(), "points", "a profile needs at least one point");
  detail::validate_points(r.points);
}
inline void validate(const ReferenceSignal& r) {
  std::visit([](const auto& kind) { validate(kind); }, r);
}

}  // namespace afsmc
