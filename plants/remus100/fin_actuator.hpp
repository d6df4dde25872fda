#pragma once

#include <algorithm>
#include <cmath>

#include "afsmc/math/angle.hpp"
#include "afsmc/parameter_error.hpp"
#include "plants/remus100/fin_servo_parameters.hpp"
#include "plants/remus100/remus100.hpp"

namespace afsmc::plants::remus100 {

//! The fin actuators: parameters plus their state, the actual deflections δ = [δs, δr] [rad]
//! that the plant sees. advance(command, h) moves them over one integration step h with the
//! command held: the command is rounded to the encoder step q (q·round(δ_cmd/q)); the servo's
//! setpoint δ_sp follows it only beyond the deadband b (δ_sp ← clamp(δ_sp, δ_cmd − b/2,
//! δ_cmd + b/2): a play of width b, no correction of an error within it); the lag is discretized
//! exactly (δ ← δ + (1 − e^(−h/τ))·(δ_sp − δ)), the change is then limited to ±rate·h and the
//! result clipped to ±δ_max. Without them all the actual deflection is the clipped command,
//! without delay. A value type; allocation-free.
class FinActuator {
 public:
  //! Throws ParameterError for invalid parameters or an initial deflection beyond the limit.
  explicit FinActuator(const FinActuatorParameters& parameters = {},
                       const FinVector& initial = FinVector::Zero())
      : parameters_(parameters), commanded_(initial), setpoint_(initial), actual_(initial) {
    parameters_.validate();
    require(initial.allFinite(), "initial", "fin deflections must be finite");
    require(initial.cwiseAbs().maxCoeff() <= parameters_.amplitude_limit, "initial",
            "fin deflection beyond amplitude_limit");
  }

  //! One step of h ≥ 0 [s] toward `command` [rad] (held over the step); returns actual(). A step
  //! h ≤ 0 records the command and leaves the deflections unchanged.
  const FinVector& advance(const FinVector& command, double h) noexcept {
    commanded_ = command;
    if (!(h > 0.0)) return actual_;
    const double tau = parameters_.time_constant;
    if (tau > 0.0 && h != cached_h_) {
      lag_gain_ = -std::expm1(-h / tau);  // 1 − e^(−h/τ)
      cached_h_ = h;
    }
    const double rate = parameters_.rate_limit;
    const bool rate_limited = rate > 0.0 && std::isfinite(rate);
    const double max_change = rate * h;
    const double limit = parameters_.amplitude_limit;
    const double q = parameters_.quantization;
    const double half_band = 0.5 * parameters_.deadband;
    for (Eigen::Index i = 0; i < actual_.size(); ++i) {
      const double target = q > 0.0 ? q * std::round(command[i] / q) : command[i];
      setpoint_[i] = std::clamp(setpoint_[i], target - half_band, target + half_band);
      const double sp = setpoint_[i];
      double next = tau > 0.0 ? actual_[i] + lag_gain_ * (sp - actual_[i]) : sp;
      if (rate_limited) next = actual_[i] + std::clamp(next - actual_[i], -max_change, max_change);
      actual_[i] = std::clamp(next, -limit, limit);
    }
    return actual_;
  }

  //! Sets the deflections [rad] (clipped to the limit), e.g. to a trim; the command too.
  void reset(const FinVector& deflection) noexcept {
    const double limit = parameters_.amplitude_limit;
    actual_ = deflection.cwiseMax(-limit).cwiseMin(limit);
    commanded_ = deflection;
    setpoint_ = actual_;
  }

  //! The last command δ_cmd = [δs, δr] [rad] (unclipped).
  [[nodiscard]] const FinVector& commanded() const noexcept { return commanded_; }
  //! The actual deflections δ = [δs, δr] [rad], |δ| ≤ δ_max.
  [[nodiscard]] const FinVector& actual() const noexcept { return actual_; }
  [[nodiscard]] const FinActuatorParameters& parameters() const noexcept { return parameters_; }

 private:
  FinActuatorParameters parameters_;
  FinVector commanded_;
  FinVector setpoint_;  // the servo's setpoint, after quantization and deadband
  FinVector actual_;
  double cached_h_ = -1.0;
  double lag_gain_ = 1.0;
};

}  // namespace afsmc::plants::remus100
