#pragma once

#include <cmath>

#include "afsmc/math/angle.hpp"
#include "afsmc/parameter_error.hpp"

// The fin servo's parameters apart from the servo (fin_actuator.hpp), so that the scenario keys
// (config.hpp) take their defaults from them without the vehicle's dynamics.

namespace afsmc::plants::remus100 {

//! Prestero's fin limit, 13.6° [rad] (CSV delta_max; thesis Tab. 2.2/A.5). Fossen's REMUS models
//! use 15° or 20°: a scenario may choose.
inline constexpr double kPresteroFinLimit = deg2rad(13.6);

//! Servo model of both fin pairs (stern planes and rudders share it): the command quantized to
//! the encoder step, then a deadband (the servo does not correct a position error within it),
//! then first-order lag, rate limit and amplitude limit.
struct FinActuatorParameters {
  double amplitude_limit = kPresteroFinLimit;  //!< |δ| ≤ δ_max > 0 [rad] (+inf = none)
  double rate_limit = 0.0;                     //!< |δ̇| ≤ this ≥ 0 [rad/s]; 0 or +inf = none
  double time_constant = 0.0;  //!< lag τ ≥ 0 [s], τ·δ̇ + δ = δ_cmd; 0 = none
  double deadband = 0.0;       //!< width b ≥ 0 [rad] of the band the servo ignores; 0 = none
  double quantization = 0.0;   //!< encoder step q ≥ 0 [rad]: commands rounded to it; 0 = none

  //! Throws ParameterError naming the offending parameter.
  void validate() const {
    require(!std::isnan(amplitude_limit) && amplitude_limit > 0.0, "amplitude_limit",
            "must be > 0 (or +inf)");
    require(!std::isnan(rate_limit) && rate_limit >= 0.0, "rate_limit",
            "must be >= 0 (0 or +inf: no rate limit)");
    require_non_negative(time_constant, "time_constant");
    require(std::isfinite(deadband) && deadband >= 0.0 && deadband < amplitude_limit, "deadband",
            "must be >= 0 and below amplitude_limit");
    require(std::isfinite(quantization) && quantization >= 0.0 && quantization < amplitude_limit,
            "quantization", "must be >= 0 and below amplitude_limit");
  }
};

}  // namespace afsmc::plants::remus100
