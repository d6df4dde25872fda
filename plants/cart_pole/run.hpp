#pragma once

#include <initializer_list>
#include <memory>
#include <string_view>
#include <utility>

#include "afsmc/chain/make_chain_run.hpp"
#include "afsmc/math/angle.hpp"
#include "afsmc/sim/run.hpp"
#include "afsmc/sim/simulation_config.hpp"
#include "plants/cart_pole/config.hpp"

// The cart–pole's run, apart from its keys (cart_pole_config.hpp): this header instantiates the
// whole loop, so that only run.cpp (the plant's make_run, afsmc/make_run.hpp) pays for it, not
// every reader of a Scenario.

namespace afsmc::plants::cart_pole {

//! The run: the true cart–pole (with the model errors) flown by the channel's law on the nominal
//! model's surface. Throws ParameterError naming the key at fault.
[[nodiscard]] inline std::unique_ptr<sim::Run> make_run(const CartPoleConfig& c,
                                                        const sim::SimulationConfig& s) {
  const CartPolePlantConfig& p = c.plant;
  const std::initializer_list<std::pair<std::string_view, std::string_view>> keys{
      {"cart_mass", "cart_mass_kg"},
      {"pole_mass", "pole_mass_kg"},
      {"pole_half_length", "pole_half_length_m"},
      {"gravity", "gravity_mps2"},
      {"track_half_length", "track_half_length_m"},
      {"force_limit", "force_limit_n"},
      {"cart_friction", "cart_friction_nsm"},
      {"pivot_friction", "pivot_friction_nms"}};
  const CartPole nominal = renamed("cart_pole", keys, [&] { return CartPole(p.nominal); });
  CartPoleParameters truth = p.nominal;
  truth.cart_mass *= p.true_mass_factor;
  truth.pole_mass *= p.true_mass_factor;
  truth.cart_friction = p.cart_friction_nsm;
  truth.pivot_friction = p.pivot_friction_nms;
  const CartPole physics = renamed("cart_pole", keys, [&] { return CartPole(truth); });
  CartPole::State q0;
  q0 << p.x0_m, p.x_dot0_mps, deg2rad(p.theta0_deg), deg2rad(p.theta_dot0_deg_s);
  return chain::make_chain_run(physics, nominal, q0, c.cart, c.acceptance.cart, s,
                               {"cart",
                                "theta",
                                "rad/s",
                                kCartPositionUnits,
                                {{"theta", c.acceptance.pole_tolerance_deg, true}}});
}

}  // namespace afsmc::plants::cart_pole
