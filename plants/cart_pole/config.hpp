#pragma once

#include <utility>
#include <vector>

#include "afsmc/chain/chain_config.hpp"
#include "afsmc/math/angle.hpp"
#include "plants/cart_pole/cart_pole.hpp"

namespace afsmc::plants::cart_pole {

//! [cart_pole]: the plant as the nominal model knows it (Barto, Sutton & Anderson 1983, as
//! openai/gym's cartpole.py flies it; docs/plants.md), where it starts, and what the nominal
//! model does not know.
struct CartPolePlantConfig {
  CartPoleParameters nominal;
  double x0_m = 0.0, x_dot0_mps = 0.0, theta0_deg = 15.0, theta_dot0_deg_s = 0.0;
  double true_mass_factor = 1.0;  //!< the true cart's and pole's masses / the nominal ones
  double cart_friction_nsm = 0.0;
  double pivot_friction_nms = 0.0;

  bool operator==(const CartPolePlantConfig&) const = default;
};

inline void describe(schema::Visitor& v, CartPolePlantConfig& c) {
  using schema::kPositive;
  CartPoleParameters& p = c.nominal;
  v.number("cart_mass_kg", p.cart_mass, {"kg", kPositive, "cart mass m_c"});
  v.number("pole_mass_kg", p.pole_mass, {"kg", kPositive, "pole mass m_p"});
  v.number("pole_half_length_m", p.pole_half_length,
           {"m", kPositive, "half the pole's length l (a uniform pole)"});
  v.number("gravity_mps2", p.gravity, {"m/s²", kPositive, "gravity g"});
  v.number("track_half_length_m", p.track_half_length,
           {"m", kPositive, "the cart leaves the track beyond +-this (the run diverges)"});
  v.number("force_limit_n", p.force_limit, {"N", kPositive, "|F| <= this"});
  v.number("x0_m", c.x0_m, {"m", schema::kAnyFinite, "initial cart position"});
  v.check(std::abs(c.x0_m) < p.track_half_length, "x0_m", "the cart must start on the track");
  v.number("x_dot0_mps", c.x_dot0_mps, {"m/s", schema::kAnyFinite, "initial cart speed"});
  v.number("theta0_deg", c.theta0_deg,
           {"deg", schema::in_open(-90, 90), "initial pole angle from upright (+: toward +x)"});
  v.number("theta_dot0_deg_s", c.theta_dot0_deg_s,
           {"deg/s", schema::kAnyFinite, "initial pole rate"});
  v.number("true_mass_factor", c.true_mass_factor,
           {"1", kPositive, "model error: the true cart's and pole's masses / the nominal ones"});
  v.number(
      "cart_friction_nsm", c.cart_friction_nsm,
      {"N·s/m", schema::kNonNegative,
       "model error: viscous friction of the cart on the track, unknown to the nominal model"});
  v.number("pivot_friction_nms", c.pivot_friction_nms,
           {"N·m·s/rad", schema::kNonNegative,
            "model error: viscous friction at the pole's pivot, unknown to the nominal model"});
}

//! [acceptance] of the cart–pole: the cart within tolerance of its target once settled, and the
//! pole upright at the end.
struct CartPoleAcceptanceConfig {
  chain::ChainAcceptanceConfig cart{0.05, 15.0, 7.5};  // hold: a quarter of its 30 s run
  double pole_tolerance_deg = 1.0;

  bool operator==(const CartPoleAcceptanceConfig&) const = default;
};

inline void describe(schema::Visitor& v, CartPoleAcceptanceConfig& a) {
  chain::describe(v, a.cart, "m", "x");
  v.number("pole_tolerance_deg", a.pole_tolerance_deg,
           {"deg", schema::kPositive, "|theta| allowed at the end of the run"});
}

//! Everything a cart–pole run needs beyond the simulation's timing.
struct CartPoleConfig {
  CartPolePlantConfig plant;
  chain::ChainChannelConfig cart = [] {
    chain::ChainChannelConfig c;
    c.reference = constant_reference(1.0);
    c.c = {0.25, 1.0};
    c.k = {5.0};
    c.form = BacksteppingForm::paper;  // the textbook cross term flips d here (docs/plants.md)
    AfsmcConfig& a = c.laws.get<AfsmcLaw>();
    a.direction = 1.0;  // d = sgn(∂ṡ/∂F) > 0 below |θ| ≈ 69° (tests/core/chain_surface_test.cpp)
    a.b0 = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    a.alpha1 = 10.0;
    a.alpha2 = 5.0;
    a.kappa0 = 5.0;
    c.laws.get<SmcLaw>() = {5.0, 0.5};
    return c;
  }();
  CartPoleAcceptanceConfig acceptance;

  bool operator==(const CartPoleConfig&) const = default;
};

inline constexpr ReferenceUnits kCartPositionUnits{"m", "m_s", "m_s2", 1.0};

inline void describe(schema::Visitor& v, CartPoleConfig& c) {
  v.table("cart_pole", "the cart-pole: parameters, initial state, model errors",
          [&](schema::Visitor& t) { describe(t, c.plant); });
  v.table(CartPole::channel_name, "the cart's position x, reached through the pole angle",
          [&](schema::Visitor& t) {
            chain::describe(t, c.cart, kCartPositionUnits, CartPole::channel_name, CartPole::rz,
                            CartPole::rx);
          });
  v.table("acceptance", "what a run must do to pass",
          [&](schema::Visitor& t) { describe(t, c.acceptance); });
}

//! The nominal chain model and the channel's configuration (what the surface is built from).
[[nodiscard]] inline CartPole nominal_chain(const CartPoleConfig& c) {
  return CartPole(c.plant.nominal);
}
[[nodiscard]] inline const chain::ChainChannelConfig& chain_channel(const CartPoleConfig& c) {
  return c.cart;
}
[[nodiscard]] inline chain::ChainChannelConfig& chain_channel(CartPoleConfig& c) {
  return c.cart;
}

//! The channel's reference and its units (the figures say it in words).
[[nodiscard]] inline std::vector<std::pair<ReferenceConfig, ReferenceUnits>> channel_references(
    const CartPoleConfig& c) {
  return {{c.cart.reference, kCartPositionUnits}};
}

}  // namespace afsmc::plants::cart_pole
