#pragma once

#include <utility>
#include <vector>

#include "afsmc/chain/chain_config.hpp"
#include "afsmc/math/angle.hpp"
#include "plants/ball_beam/ball_beam.hpp"

namespace afsmc::plants::ball_beam {

//! [ball_beam]: the plant as the nominal model knows it (parameters of cklb/pymoskito's
//! ball-and-beam example, after Hauser et al. 1992; docs/plants.md), where it starts, and what
//! the nominal model does not know.
struct BallBeamPlantConfig {
  BallBeamParameters nominal;
  double r0_m = -0.3, r_dot0_mps = 0.0, alpha0_deg = 0.0, alpha_dot0_deg_s = 0.0;
  double true_mass_factor = 1.0;  //!< the true ball's mass (and inertia) / the nominal one
  double pivot_friction_nms = 0.0;

  bool operator==(const BallBeamPlantConfig&) const = default;
};

inline void describe(schema::Visitor& v, BallBeamPlantConfig& c) {
  using schema::kPositive;
  BallBeamParameters& p = c.nominal;
  v.number("ball_mass_kg", p.ball_mass, {"kg", kPositive, "ball mass M"});
  v.number("ball_radius_m", p.ball_radius, {"m", kPositive, "ball radius R"});
  v.number("ball_inertia_kgm2", p.ball_inertia, {"kg·m²", kPositive, "ball inertia J_b"});
  v.number("beam_inertia_kgm2", p.beam_inertia, {"kg·m²", kPositive, "beam inertia J"});
  v.number("gravity_mps2", p.gravity, {"m/s²", kPositive, "gravity g"});
  v.number("beam_length_m", p.beam_length,
           {"m", kPositive, "the ball leaves the beam beyond +-length/2 (the run diverges)"});
  v.number("torque_limit_nm", p.torque_limit, {"N·m", kPositive, "|tau| <= this"});
  v.number("r0_m", c.r0_m, {"m", schema::kAnyFinite, "initial ball position r"});
  v.check(std::abs(c.r0_m) < 0.5 * p.beam_length, "r0_m", "the ball must start on the beam");
  v.number("r_dot0_mps", c.r_dot0_mps, {"m/s", schema::kAnyFinite, "initial ball speed"});
  v.number("alpha0_deg", c.alpha0_deg,
           {"deg", schema::in_open(-80, 80), "initial beam angle alpha"});
  v.number("alpha_dot0_deg_s", c.alpha_dot0_deg_s,
           {"deg/s", schema::kAnyFinite, "initial beam rate"});
  v.number("true_mass_factor", c.true_mass_factor,
           {"1", kPositive, "model error: the true ball's mass and inertia / the nominal ones"});
  v.number("pivot_friction_nms", c.pivot_friction_nms,
           {"N·m·s/rad", schema::kNonNegative,
            "model error: viscous friction at the pivot, unknown to the nominal model"});
}

//! Everything a ball-and-beam run needs beyond the simulation's timing.
struct BallBeamConfig {
  BallBeamPlantConfig plant;
  chain::ChainChannelConfig position = [] {
    chain::ChainChannelConfig c;
    c.reference = constant_reference(0.3);
    c.c = {1.0, 2.0};
    c.k = {4.0};
    AfsmcConfig& a = c.laws.get<AfsmcLaw>();
    a.direction = -1.0;  // d = sgn(∂ṡ/∂τ) < 0 over the whole beam (tests/core)
    a.s_max = 1.0;
    a.b0 = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    a.alpha1 = 2.0;
    a.alpha2 = 1.0;
    c.laws.get<SmcLaw>().delta = 1.0;
    return c;
  }();
  chain::ChainAcceptanceConfig acceptance{0.01, 10.0, 5.0};  // hold: a quarter of its 20 s run

  bool operator==(const BallBeamConfig&) const = default;
};

inline constexpr ReferenceUnits kBallPositionUnits{"m", "m_s", "m_s2", 1.0};

inline void describe(schema::Visitor& v, BallBeamConfig& c) {
  v.table("ball_beam", "the ball and beam: parameters, initial state, model errors",
          [&](schema::Visitor& t) { describe(t, c.plant); });
  v.table(BallBeam::channel_name, "the ball's position r, reached through the beam angle",
          [&](schema::Visitor& t) {
            chain::describe(t, c.position, kBallPositionUnits, BallBeam::channel_name, BallBeam::rz,
                            BallBeam::rx);
          });
  v.table("acceptance", "what a run must do to pass",
          [&](schema::Visitor& t) { chain::describe(t, c.acceptance, "m", "r"); });
}

//! The nominal chain model and the channel's configuration (what the surface is built from).
[[nodiscard]] inline BallBeam nominal_chain(const BallBeamConfig& c) {
  return BallBeam(c.plant.nominal);
}
[[nodiscard]] inline const chain::ChainChannelConfig& chain_channel(const BallBeamConfig& c) {
  return c.position;
}
[[nodiscard]] inline chain::ChainChannelConfig& chain_channel(BallBeamConfig& c) {
  return c.position;
}

//! The channel's reference and its units (the figures say it in words).
[[nodiscard]] inline std::vector<std::pair<ReferenceConfig, ReferenceUnits>> channel_references(
    const BallBeamConfig& c) {
  return {{c.position.reference, kBallPositionUnits}};
}

}  // namespace afsmc::plants::ball_beam
