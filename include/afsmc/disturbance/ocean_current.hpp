#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>

#include "afsmc/disturbance/gauss_markov.hpp"
#include "afsmc/parameter_error.hpp"
#include "afsmc/random.hpp"

namespace afsmc {

//! No current: v_c = 0.
struct NoCurrent {};

//! A current constant in NED: speed V_c along the direction given by two earth-frame angles.
struct ConstantCurrent {
  double speed = 0.0;             //!< V_c ≥ 0 [m/s]
  double horizontal_angle = 0.0;  //!< β_c [rad]: direction it flows toward, from north to east
  double vertical_angle = 0.0;    //!< α_c [rad]: below the horizontal (> 0: flows downward)
};

//! A current direction angle: fixed [rad], or its own Gauss–Markov process [rad].
using CurrentAngle = std::variant<double, GaussMarkovParameters>;

//! The paper's current (Eq. (87), Fig. 1): the speed is a saturated first-order Gauss–Markov
//! process [m/s]; the direction angles are fixed or each its own Gauss–Markov process [rad].
//! A negative speed (if the bounds allow it) flows toward the opposite direction.
struct GaussMarkovCurrent {
  GaussMarkovParameters speed;          //!< V_c process [m/s]
  CurrentAngle horizontal_angle = 0.0;  //!< β_c [rad] (as in ConstantCurrent)
  CurrentAngle vertical_angle = 0.0;    //!< α_c [rad] (as in ConstantCurrent)
};

//! The closed set of current models.
using OceanCurrentModel = std::variant<NoCurrent, ConstantCurrent, GaussMarkovCurrent>;

//! v_c = V_c·[cos α_c·cos β_c, cos α_c·sin β_c, sin α_c] [m/s] in NED: β_c is the azimuth of the
//! flow (toward, from north, positive to east) and α_c its angle below the horizontal.
[[nodiscard]] inline Eigen::Vector3d current_velocity_ned(double speed, double horizontal_angle,
                                                          double vertical_angle) noexcept {
  const double horizontal = speed * std::cos(vertical_angle);
  return {horizontal * std::cos(horizontal_angle), horizontal * std::sin(horizontal_angle),
          speed * std::sin(vertical_angle)};
}

namespace detail {

inline void validate_angle(const CurrentAngle& angle, const std::string& name) {
  if (const double* fixed = std::get_if<double>(&angle)) {
    require_finite(*fixed, name);
  } else {
    try {
      std::get<GaussMarkovParameters>(angle).validate();
    } catch (const ParameterError& e) {
      rethrow_under(e, name);
    }
  }
}

}  // namespace detail

//! Throws ParameterError naming the offending parameter ("speed", "speed.mu0",
//! "horizontal_angle.maximum", …).
inline void validate(const OceanCurrentModel& model) {
  if (const auto* constant = std::get_if<ConstantCurrent>(&model)) {
    require_non_negative(constant->speed, "speed");
    require_finite(constant->horizontal_angle, "horizontal_angle");
    require_finite(constant->vertical_angle, "vertical_angle");
  } else if (const auto* random = std::get_if<GaussMarkovCurrent>(&model)) {
    try {
      random->speed.validate();
    } catch (const ParameterError& e) {
      rethrow_under(e, "speed");
    }
    detail::validate_angle(random->horizontal_angle, "horizontal_angle");
    detail::validate_angle(random->vertical_angle, "vertical_angle");
  }
}

//! An ocean current as the simulator sees it: a model plus, for the Gauss–Markov model, the
//! processes' states and their own generators (independent streams derived from one seed).
//! advance(h) once per integration step; velocity_ned() is held over that step (the plant's
//! derivative takes it as a constant, see Remus100::derivative). A value type; advance and
//! velocity_ned allocate nothing.
class OceanCurrent {
 public:
  //! Throws ParameterError (see validate(const OceanCurrentModel&)).
  explicit OceanCurrent(const OceanCurrentModel& model = NoCurrent{}, std::uint64_t seed = 0)
      : model_(model),
        speed_(unused(), 0),
        horizontal_angle_(unused(), 0),
        vertical_angle_(unused(), 0) {
    validate(model_);
    SplitMix64 streams(seed);
    if (const auto* constant = std::get_if<ConstantCurrent>(&model_)) {
      speed_value_ = constant->speed;
      horizontal_angle_value_ = constant->horizontal_angle;
      vertical_angle_value_ = constant->vertical_angle;
    } else if (const auto* random = std::get_if<GaussMarkovCurrent>(&model_)) {
      speed_ = GaussMarkov(random->speed, streams());
      speed_value_ = speed_.value();
      random_speed_ = true;
      horizontal_angle_value_ = init_angle(random->horizontal_angle, horizontal_angle_,
                                           random_horizontal_angle_, streams());
      vertical_angle_value_ =
          init_angle(random->vertical_angle, vertical_angle_, random_vertical_angle_, streams());
    }
    update_velocity();
  }

  //! Advances the random processes by one step h [s] (no-op for none/constant).
  void advance(double h) noexcept {
    if (!random_speed_) return;
    speed_value_ = speed_.advance(h);
    if (random_horizontal_angle_) horizontal_angle_value_ = horizontal_angle_.advance(h);
    if (random_vertical_angle_) vertical_angle_value_ = vertical_angle_.advance(h);
    update_velocity();
  }

  //! v_c in NED [m/s].
  [[nodiscard]] const Eigen::Vector3d& velocity_ned() const noexcept { return velocity_; }
  //! V_c [m/s].
  [[nodiscard]] double speed() const noexcept { return speed_value_; }
  //! β_c [rad].
  [[nodiscard]] double horizontal_angle() const noexcept { return horizontal_angle_value_; }
  //! α_c [rad].
  [[nodiscard]] double vertical_angle() const noexcept { return vertical_angle_value_; }
  [[nodiscard]] const OceanCurrentModel& model() const noexcept { return model_; }

 private:
  static GaussMarkovParameters unused() noexcept { return {}; }

  static double init_angle(const CurrentAngle& angle, GaussMarkov& process, bool& random,
                           std::uint64_t seed) {
    if (const double* fixed = std::get_if<double>(&angle)) return *fixed;
    process = GaussMarkov(std::get<GaussMarkovParameters>(angle), seed);
    random = true;
    return process.value();
  }

  void update_velocity() noexcept {
    velocity_ = current_velocity_ned(speed_value_, horizontal_angle_value_, vertical_angle_value_);
  }

  OceanCurrentModel model_;
  GaussMarkov speed_;
  GaussMarkov horizontal_angle_;
  GaussMarkov vertical_angle_;
  bool random_speed_ = false;
  bool random_horizontal_angle_ = false;
  bool random_vertical_angle_ = false;
  double speed_value_ = 0.0;
  double horizontal_angle_value_ = 0.0;
  double vertical_angle_value_ = 0.0;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace afsmc
