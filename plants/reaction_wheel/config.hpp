#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include "afsmc/chain/chain_config.hpp"
#include "afsmc/math/angle.hpp"
#include "plants/reaction_wheel/reaction_wheel.hpp"

namespace afsmc::plants::reaction_wheel {

//! [reaction_wheel]: the plant as the nominal model knows it (docs/plants.md), where it starts,
//! and what the nominal model does not know.
struct ReactionWheelPlantConfig {
  ReactionWheelParameters nominal;
  double theta0_deg = 10.0, theta_dot0_deg_s = 0.0, omega0_rad_s = 0.0;
  double true_mass_factor = 1.0;  //!< the true pendulum's mass and inertia / the nominal ones
  double bearing_friction_nms = 0.0;

  bool operator==(const ReactionWheelPlantConfig&) const = default;
};

inline void describe(schema::Visitor& v, ReactionWheelPlantConfig& c) {
  using schema::kPositive;
  ReactionWheelParameters& p = c.nominal;
  v.number("pendulum_mass_kg", p.pendulum_mass, {"kg", kPositive, "pendulum mass m1"});
  v.number("pendulum_com_m", p.pendulum_com,
           {"m", kPositive, "pivot to the pendulum's centre of mass l_c1"});
  v.number("pendulum_inertia_kgm2", p.pendulum_inertia,
           {"kg·m²", kPositive, "pendulum inertia I1 about its centre of mass"});
  v.number("wheel_distance_m", p.wheel_distance, {"m", kPositive, "pivot to the wheel's axle l1"});
  v.number("wheel_mass_kg", p.wheel_mass, {"kg", kPositive, "wheel mass m2"});
  v.number("wheel_inertia_kgm2", p.wheel_inertia,
           {"kg·m²", kPositive, "wheel inertia I2 about its axle"});
  v.number("gravity_mps2", p.gravity, {"m/s²", kPositive, "gravity g"});
  v.number("torque_limit_nm", p.torque_limit, {"N·m", kPositive, "|tau| <= this"});
  v.number("theta0_deg", c.theta0_deg,
           {"deg", schema::in_open(-90, 90), "initial pendulum angle from upright"});
  v.number("theta_dot0_deg_s", c.theta_dot0_deg_s,
           {"deg/s", schema::kAnyFinite, "initial pendulum rate"});
  v.number("omega0_rad_s", c.omega0_rad_s,
           {"rad/s", schema::kAnyFinite, "initial wheel speed (relative to the pendulum)"});
  v.number("true_mass_factor", c.true_mass_factor,
           {"1", kPositive,
            "model error: the true pendulum's mass and inertia / the nominal ones (the wheel's "
            "are known)"});
  v.number("bearing_friction_nms", c.bearing_friction_nms,
           {"N·m·s/rad", schema::kNonNegative,
            "model error: viscous friction of the wheel's bearing, unknown to the nominal model"});
}

//! [acceptance] of the reaction wheel pendulum: the wheel's speed within tolerance of its
//! reference once settled, and the pendulum upright at the end.
struct ReactionWheelAcceptanceConfig {
  chain::ChainAcceptanceConfig wheel{2.0, 20.0, 15.0};  // hold: a quarter of its 60 s run
  double pendulum_tolerance_deg = 0.5;

  bool operator==(const ReactionWheelAcceptanceConfig&) const = default;
};

inline void describe(schema::Visitor& v, ReactionWheelAcceptanceConfig& a) {
  chain::describe(v, a.wheel, "rad_s", "omega");
  v.number("pendulum_tolerance_deg", a.pendulum_tolerance_deg,
           {"deg", schema::kPositive, "|theta| allowed at the end of the run"});
}

//! Everything a reaction wheel pendulum run needs beyond the simulation's timing.
struct ReactionWheelConfig {
  ReactionWheelPlantConfig plant;
  chain::ChainChannelConfig wheel = [] {
    chain::ChainChannelConfig c;
    c.reference = constant_reference(0.0);
    c.c = {0.5};
    c.k = {10.0};
    c.form = BacksteppingForm::paper;
    AfsmcConfig& a = c.laws.get<AfsmcLaw>();
    a.direction = 1.0;  // d = sgn(∂ṡ/∂τ) > 0: ṡ = −θ̈ + … and ∂θ̈/∂τ = −1/(d11 − I2)
    a.b0 = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    a.alpha1 = 1.0;
    a.alpha2 = 0.5;
    c.laws.get<SmcLaw>() = {0.5, 0.1};
    return c;
  }();
  ReactionWheelAcceptanceConfig acceptance;

  bool operator==(const ReactionWheelConfig&) const = default;
};

inline constexpr ReferenceUnits kWheelSpeedUnits{"rad_s", "rad_s2", "rad_s3", 1.0};

inline void describe(schema::Visitor& v, ReactionWheelConfig& c) {
  v.table("reaction_wheel", "the reaction wheel pendulum: parameters, initial state, model errors",
          [&](schema::Visitor& t) { describe(t, c.plant); });
  v.table(ReactionWheel::channel_name,
          "the wheel's speed omega (the pendulum's momentum), reached through the pendulum angle",
          [&](schema::Visitor& t) {
            chain::describe(t, c.wheel, kWheelSpeedUnits, ReactionWheel::channel_name,
                            ReactionWheel::rz, ReactionWheel::rx);
          });
  v.table("acceptance", "what a run must do to pass",
          [&](schema::Visitor& t) { describe(t, c.acceptance); });
}

//! The nominal chain model and the channel's configuration (what the surface is built from).
[[nodiscard]] inline ReactionWheel nominal_chain(const ReactionWheelConfig& c) {
  return ReactionWheel(c.plant.nominal);
}
[[nodiscard]] inline const chain::ChainChannelConfig& chain_channel(const ReactionWheelConfig& c) {
  return c.wheel;
}
[[nodiscard]] inline chain::ChainChannelConfig& chain_channel(ReactionWheelConfig& c) {
  return c.wheel;
}

//! The channel's reference and its units (the figures say it in words).
[[nodiscard]] inline std::vector<std::pair<ReferenceConfig, ReferenceUnits>> channel_references(
    const ReactionWheelConfig& c) {
  return {{c.wheel.reference, kWheelSpeedUnits}};
}

}  // namespace afsmc::plants::reaction_wheel
