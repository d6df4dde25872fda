#pragma once

#include <utility>
#include <vector>

#include "afsmc/chain/chain_config.hpp"
#include "afsmc/math/angle.hpp"
#include "plants/tora/tora.hpp"

namespace afsmc::plants::tora {

//! [tora]: the plant as the nominal model knows it (the normalized TORA benchmark; ε = 0.1 as
//! in the verification benchmarks of docs/plants.md), where it starts, and what the nominal
//! model does not know. Non-dimensional units ("nd") but the rotor angle.
struct ToraPlantConfig {
  ToraParameters nominal;
  double xi0_nd = 1.0, xi_dot0_nd = 0.0, theta0_deg = 0.0, theta_dot0_nd = 0.0;
  double true_coupling_factor = 1.0;  //!< the true ε / the nominal one
  double rotor_friction_nd = 0.0;

  bool operator==(const ToraPlantConfig&) const = default;
};

inline void describe(schema::Visitor& v, ToraPlantConfig& c) {
  ToraParameters& p = c.nominal;
  v.number("coupling", p.coupling,
           {"1", schema::in_open(0, 1), "epsilon, the platform-rotor coupling"});
  v.number("displacement_limit_nd", p.displacement_limit,
           {"nd", schema::kPositive, "the platform hits its stops beyond +-this (diverged)"});
  v.number("torque_limit_nd", p.torque_limit, {"nd", schema::kPositive, "|u| <= this"});
  v.number("xi0_nd", c.xi0_nd, {"nd", schema::kAnyFinite, "initial platform displacement"});
  v.check(std::abs(c.xi0_nd) < p.displacement_limit, "xi0_nd",
          "the platform must start within its stops");
  v.number("xi_dot0_nd", c.xi_dot0_nd, {"nd", schema::kAnyFinite, "initial platform speed"});
  v.number("theta0_deg", c.theta0_deg, {"deg", schema::kAnyFinite, "initial rotor angle"});
  v.number("theta_dot0_nd", c.theta_dot0_nd, {"nd", schema::kAnyFinite, "initial rotor rate"});
  v.number("true_coupling_factor", c.true_coupling_factor,
           {"1", schema::kPositive, "model error: the true epsilon / the nominal one"});
  v.check(c.true_coupling_factor * p.coupling < 1.0, "true_coupling_factor",
          "the true epsilon must stay below 1");
  v.number("rotor_friction_nd", c.rotor_friction_nd,
           {"nd", schema::kNonNegative,
            "model error: viscous friction of the rotor, unknown to the nominal model"});
}

//! Everything a TORA run needs beyond the simulation's timing.
struct ToraConfig {
  ToraPlantConfig plant;
  chain::ChainChannelConfig platform = [] {
    chain::ChainChannelConfig c;
    c.reference = constant_reference(0.0);
    c.c = {0.01, 0.1};
    c.k = {2.0};
    c.form = BacksteppingForm::paper;
    AfsmcConfig& a = c.laws.get<AfsmcLaw>();
    a.direction = -1.0;  // d = sgn(∂ṡ/∂u) < 0 (tests/core/chain_surface_test.cpp)
    a.b0 = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    a.alpha1 = 1.0;
    a.alpha2 = 0.5;
    c.laws.get<SmcLaw>() = {0.5, 0.1};
    return c;
  }();
  chain::ChainAcceptanceConfig acceptance{0.05, 150.0, 50.0};  // hold: a quarter of 200

  bool operator==(const ToraConfig&) const = default;
};

inline constexpr ReferenceUnits kPlatformUnits{"nd", "nd", "nd", 1.0};

inline void describe(schema::Visitor& v, ToraConfig& c) {
  v.table("tora", "TORA: coupling, initial state, model errors",
          [&](schema::Visitor& t) { describe(t, c.plant); });
  v.table(Tora::channel_name, "the platform's displacement, reached through the rotor angle",
          [&](schema::Visitor& t) {
            chain::describe(t, c.platform, kPlatformUnits, Tora::channel_name, Tora::rz, Tora::rx);
          });
  v.table("acceptance", "what a run must do to pass",
          [&](schema::Visitor& t) { chain::describe(t, c.acceptance, "nd", "xi"); });
}

//! The nominal chain model and the channel's configuration (what the surface is built from).
[[nodiscard]] inline Tora nominal_chain(const ToraConfig& c) {
  return Tora(c.plant.nominal);
}
[[nodiscard]] inline const chain::ChainChannelConfig& chain_channel(const ToraConfig& c) {
  return c.platform;
}
[[nodiscard]] inline chain::ChainChannelConfig& chain_channel(ToraConfig& c) {
  return c.platform;
}

//! The channel's reference and its units (the figures say it in words).
[[nodiscard]] inline std::vector<std::pair<ReferenceConfig, ReferenceUnits>> channel_references(
    const ToraConfig& c) {
  return {{c.platform.reference, kPlatformUnits}};
}

}  // namespace afsmc::plants::tora
