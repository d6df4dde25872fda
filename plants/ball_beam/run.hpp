#pragma once

#include <initializer_list>
#include <memory>
#include <string_view>
#include <utility>

#include "afsmc/chain/make_chain_run.hpp"
#include "afsmc/math/angle.hpp"
#include "afsmc/sim/run.hpp"
#include "afsmc/sim/simulation_config.hpp"
#include "plants/ball_beam/config.hpp"

// The ball and beam's run, apart from its keys (ball_beam_config.hpp): this header instantiates the
// whole loop, so that only run.cpp (the plant's make_run, afsmc/make_run.hpp) pays for it, not
// every reader of a Scenario.

namespace afsmc::plants::ball_beam {

//! The run: the true ball and beam (with the model errors) flown by the channel's law on the
//! nominal model's surface. Throws ParameterError naming the key at fault.
[[nodiscard]] inline std::unique_ptr<sim::Run> make_run(const BallBeamConfig& c,
                                                        const sim::SimulationConfig& s) {
  const BallBeamPlantConfig& p = c.plant;
  const std::initializer_list<std::pair<std::string_view, std::string_view>> keys{
      {"ball_mass", "ball_mass_kg"},         {"ball_radius", "ball_radius_m"},
      {"ball_inertia", "ball_inertia_kgm2"}, {"beam_inertia", "beam_inertia_kgm2"},
      {"gravity", "gravity_mps2"},           {"beam_length", "beam_length_m"},
      {"torque_limit", "torque_limit_nm"},   {"pivot_friction", "pivot_friction_nms"}};
  const BallBeam nominal = renamed("ball_beam", keys, [&] { return BallBeam(p.nominal); });
  BallBeamParameters truth = p.nominal;
  truth.ball_mass *= p.true_mass_factor;
  truth.ball_inertia *= p.true_mass_factor;
  truth.pivot_friction = p.pivot_friction_nms;
  const BallBeam physics = renamed("ball_beam", keys, [&] { return BallBeam(truth); });
  BallBeam::State q0;
  q0 << p.r0_m, p.r_dot0_mps, deg2rad(p.alpha0_deg), deg2rad(p.alpha_dot0_deg_s);
  return chain::make_chain_run(physics, nominal, q0, c.position, c.acceptance, s,
                               {"ball", "alpha", "rad/s", kBallPositionUnits, {}});
}

}  // namespace afsmc::plants::ball_beam
