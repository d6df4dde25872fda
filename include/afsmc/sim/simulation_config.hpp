#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "afsmc/schema/schema.hpp"

namespace afsmc::sim {

//! Limits that keep a scenario from asking for a run that cannot finish or fit in memory.
inline constexpr double kMaxPlantSteps = 2e8;  //!< plant integration steps of one run
inline constexpr double kMaxLogRows = 2e7;     //!< logged rows of one run
//! The longest computation delay, in control periods (the loop keeps that many commands).
inline constexpr int kMaxDelayPeriods = 10;

//! [simulation]: the timing of a run, for every plant.
struct SimulationConfig {
  double duration_s = 200.0;
  double step_s = 0.01;
  double control_period_s = 0.01;
  double log_period_s = 0.05;
  std::int64_t seed = 1;
  //! From a sample t_k to its command reaching the actuators [s]: 0 (the command acts over
  //! [t_k, t_k + Ts), a ZOH) or an integer multiple of step_s up to kMaxDelayPeriods periods.
  double computation_delay_s = 0.0;

  bool operator==(const SimulationConfig&) const = default;
};

//! Whether big/small is an integer ≥ 1 (to 1e-9 relative).
[[nodiscard]] inline bool is_multiple(double big, double small) noexcept {
  const double ratio = big / small;
  return ratio >= 1.0 - 1e-9 && std::abs(ratio - std::round(ratio)) <= 1e-9 * ratio;
}

//! A sensor's sample rate [Hz] in control periods of Ts [s]: 1 for 0 (every period), else
//! round(1/(rate·Ts)); 0 when 1/rate is not an integer multiple of Ts (≥ 1).
[[nodiscard]] inline int sensor_every(double rate_hz, double Ts) noexcept {
  if (rate_hz == 0.0) return 1;
  if (!(rate_hz > 0.0) || !is_multiple(1.0 / rate_hz, Ts)) return 0;
  return static_cast<int>(std::lround(1.0 / (rate_hz * Ts)));
}

inline void describe(schema::Visitor& v, SimulationConfig& s) {
  v.number("duration_s", s.duration_s, {"s", schema::kPositive, "run length"});
  v.number("step_s", s.step_s, {"s", schema::kPositive, "plant integration step h (RK4)"});
  v.number("control_period_s", s.control_period_s,
           {"s", schema::kPositive, "controller period Ts, an integer multiple of step_s"});
  v.number("log_period_s", s.log_period_s,
           {"s", schema::kPositive, "logging period, an integer multiple of control_period_s"});
  v.number("computation_delay_s", s.computation_delay_s,
           {"s", schema::kNonNegative,
            "from a sample to its command reaching the actuators (the autopilot's computation "
            "and bus): 0 or an integer multiple of step_s, at most 10 control periods"});
  v.integer("seed", s.seed, 0, std::numeric_limits<std::int64_t>::max(),
            {"", {}, "seed of every random process of the run"});
  const auto text = schema::shortest;
  v.check(is_multiple(s.control_period_s, s.step_s), "control_period_s",
          "must be an integer multiple of step_s = " + text(s.step_s));
  v.check(is_multiple(s.log_period_s, s.control_period_s), "log_period_s",
          "must be an integer multiple of control_period_s = " + text(s.control_period_s));
  v.check(s.computation_delay_s == 0.0 || is_multiple(s.computation_delay_s, s.step_s),
          "computation_delay_s", "must be 0 or an integer multiple of step_s = " + text(s.step_s));
  v.check(
      !(s.computation_delay_s > kMaxDelayPeriods * s.control_period_s * (1.0 + 1e-9)),
      "computation_delay_s",
      "must be at most 10 control periods (" + text(kMaxDelayPeriods * s.control_period_s) + " s)");
  // A run of N = round(duration_s/control_period_s) control periods: at least one (N = 0 would
  // fly nothing and report the run finished).
  v.check(!(s.duration_s < s.control_period_s), "duration_s",
          "must be >= control_period_s = " + text(s.control_period_s) +
              ": a shorter run flies no control period");
  // Blame the key that makes the run too long: a tiny step, else the duration.
  const double steps = s.duration_s / s.step_s;
  v.check(!(steps > kMaxPlantSteps), s.step_s < SimulationConfig{}.step_s ? "step_s" : "duration_s",
          "the run would take " + text(steps) + " plant steps (duration_s/step_s); at most 2e8");
  v.check(!(s.duration_s / s.log_period_s > kMaxLogRows), "log_period_s",
          "the run would log " + text(s.duration_s / s.log_period_s) + " rows; at most 2e7");
}

}  // namespace afsmc::sim
