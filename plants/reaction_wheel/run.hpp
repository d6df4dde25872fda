#pragma once

#include <initializer_list>
#include <memory>
#include <string_view>
#include <utility>

#include "afsmc/chain/make_chain_run.hpp"
#include "afsmc/math/angle.hpp"
#include "afsmc/sim/run.hpp"
#include "afsmc/sim/simulation_config.hpp"
#include "plants/reaction_wheel/config.hpp"

// The reaction wheel pendulum's run, apart from its keys (config.hpp): this header instantiates
// the whole loop, so that only run.cpp (the plant's make_run, afsmc/make_run.hpp) pays for it.

namespace afsmc::plants::reaction_wheel {

//! The run: the true pendulum (with the model errors) flown by the channel's law on the nominal
//! model's surface. Throws ParameterError naming the key at fault.
[[nodiscard]] inline std::unique_ptr<sim::Run> make_run(const ReactionWheelConfig& c,
                                                        const sim::SimulationConfig& s) {
  const ReactionWheelPlantConfig& p = c.plant;
  const std::initializer_list<std::pair<std::string_view, std::string_view>> keys{
      {"pendulum_mass", "pendulum_mass_kg"},
      {"pendulum_com", "pendulum_com_m"},
      {"pendulum_inertia", "pendulum_inertia_kgm2"},
      {"wheel_distance", "wheel_distance_m"},
      {"wheel_mass", "wheel_mass_kg"},
      {"wheel_inertia", "wheel_inertia_kgm2"},
      {"gravity", "gravity_mps2"},
      {"torque_limit", "torque_limit_nm"},
      {"bearing_friction", "bearing_friction_nms"}};
  const ReactionWheel nominal =
      renamed("reaction_wheel", keys, [&] { return ReactionWheel(p.nominal); });
  ReactionWheelParameters truth = p.nominal;
  truth.pendulum_mass *= p.true_mass_factor;
  truth.pendulum_inertia *= p.true_mass_factor;
  truth.bearing_friction = p.bearing_friction_nms;
  const ReactionWheel physics =
      renamed("reaction_wheel", keys, [&] { return ReactionWheel(truth); });
  ReactionWheel::State q0;
  q0 << deg2rad(p.theta0_deg), deg2rad(p.theta_dot0_deg_s), p.omega0_rad_s;
  return chain::make_chain_run(physics, nominal, q0, c.wheel, c.acceptance.wheel, s,
                               {"wheel",
                                "theta",
                                "rad/s",
                                kWheelSpeedUnits,
                                {{"theta", c.acceptance.pendulum_tolerance_deg, true}}});
}

}  // namespace afsmc::plants::reaction_wheel
