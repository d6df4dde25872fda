#pragma once

#include <initializer_list>
#include <memory>
#include <string_view>
#include <utility>

#include "afsmc/chain/make_chain_run.hpp"
#include "afsmc/math/angle.hpp"
#include "afsmc/sim/run.hpp"
#include "afsmc/sim/simulation_config.hpp"
#include "plants/tora/config.hpp"

// The TORA's run, apart from its keys (tora_config.hpp): this header instantiates the
// whole loop, so that only run.cpp (the plant's make_run, afsmc/make_run.hpp) pays for it, not
// every reader of a Scenario.

namespace afsmc::plants::tora {

//! The run: the true TORA (with the model errors) flown by the channel's law on the nominal
//! model's surface. Throws ParameterError naming the key at fault.
[[nodiscard]] inline std::unique_ptr<sim::Run> make_run(const ToraConfig& c,
                                                        const sim::SimulationConfig& s) {
  const ToraPlantConfig& p = c.plant;
  const std::initializer_list<std::pair<std::string_view, std::string_view>> keys{
      {"coupling", "coupling"},
      {"displacement_limit", "displacement_limit_nd"},
      {"torque_limit", "torque_limit_nd"},
      {"rotor_friction", "rotor_friction_nd"}};
  const Tora nominal = renamed("tora", keys, [&] { return Tora(p.nominal); });
  ToraParameters truth = p.nominal;
  truth.coupling *= p.true_coupling_factor;
  truth.rotor_friction = p.rotor_friction_nd;
  const Tora physics = renamed("tora", keys, [&] { return Tora(truth); });
  Tora::State q0;
  q0 << p.xi0_nd, p.xi_dot0_nd, deg2rad(p.theta0_deg), p.theta_dot0_nd;
  return chain::make_chain_run(physics, nominal, q0, c.platform, c.acceptance, s,
                               {"platform", "theta", "nd", kPlatformUnits, {}});
}

}  // namespace afsmc::plants::tora
