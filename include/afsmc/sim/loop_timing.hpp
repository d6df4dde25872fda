#pragma once

#include <cmath>
#include <cstdint>

#include "afsmc/parameter_error.hpp"
#include "afsmc/sim/simulation_config.hpp"

namespace afsmc::sim {

//! The sampling of a run in integers: N = duration/Ts control periods of n = Ts/h plant steps,
//! a row logged every m = log_period/Ts periods.
struct LoopTiming {
  double duration = 0;     //!< [s]
  double Ts = 0;           //!< control period [s]
  double h = 0;            //!< plant step Ts/n [s]
  int substeps = 1;        //!< n
  int log_every = 1;       //!< m
  std::int64_t steps = 0;  //!< N
  int delay_steps = 0;     //!< the computation delay in plant steps, ≤ kMaxDelayPeriods·n

  //! Throws ParameterError naming the key ("control_period_s", "log_period_s", …) at fault.
  [[nodiscard]] static LoopTiming of(const SimulationConfig& s) {
    require_positive(s.duration_s, "duration_s");
    require_positive(s.step_s, "step_s");
    require_positive(s.control_period_s, "control_period_s");
    require_positive(s.log_period_s, "log_period_s");
    require(is_multiple(s.control_period_s, s.step_s), "control_period_s",
            "must be an integer multiple of step_s");
    require(is_multiple(s.log_period_s, s.control_period_s), "log_period_s",
            "must be an integer multiple of control_period_s");
    require_non_negative(s.computation_delay_s, "computation_delay_s");
    require(s.computation_delay_s == 0.0 || is_multiple(s.computation_delay_s, s.step_s),
            "computation_delay_s", "must be 0 or an integer multiple of step_s");
    require(!(s.computation_delay_s > kMaxDelayPeriods * s.control_period_s * (1.0 + 1e-9)),
            "computation_delay_s", "must be at most 10 control periods");
    require(!(s.duration_s / s.step_s > kMaxPlantSteps), "duration_s",
            "the run would take more than 2e8 plant steps");
    require(!(s.duration_s / s.log_period_s > kMaxLogRows), "log_period_s",
            "the run would log more than 2e7 rows");
    LoopTiming t;
    t.duration = s.duration_s;
    t.Ts = s.control_period_s;
    t.substeps = static_cast<int>(std::lround(s.control_period_s / s.step_s));
    t.h = t.Ts / t.substeps;
    t.log_every = static_cast<int>(std::lround(s.log_period_s / s.control_period_s));
    t.steps = static_cast<std::int64_t>(std::llround(s.duration_s / t.Ts));
    t.delay_steps = static_cast<int>(std::lround(s.computation_delay_s / s.step_s));
    return t;
  }
};

}  // namespace afsmc::sim
