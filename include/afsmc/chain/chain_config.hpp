#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "afsmc/chain/chain_navigation_config.hpp"
#include "afsmc/laws/builtin_laws.hpp"
#include "afsmc/reference/reference_config.hpp"
#include "afsmc/schema/acceptance_window.hpp"
#include "afsmc/schema/schema.hpp"
#include "afsmc/surface/chain_surface_gains.hpp"

namespace afsmc::chain {

inline constexpr std::array kBacksteppingFormValues{BacksteppingForm::paper,
                                                    BacksteppingForm::textbook};
inline constexpr std::array<schema::Choice, 2> kBacksteppingFormChoices{{
    {"paper",
     "phi_j+1 = d(phi_j)/dt - K_j e_j, no cross terms (as the paper flies Eqs. (73)-(80))"},
    {"textbook", "Eq. (27) in full: the cross terms that make dV/dt = -W - sum K_j e_j^2"},
}};
inline constexpr schema::Choices<BacksteppingForm> kBacksteppingForms{kBacksteppingFormValues,
                                                                      kBacksteppingFormChoices};

//! The channel of an under-actuated chain plant (ball and beam, cart–pole, TORA): the reference
//! of the un-actuated output z₁, the surface's gains (surface/chain_surface.hpp) and the law;
//! and the loop around it: the actuator's lag, the sensors and the estimator.
struct ChainChannelConfig {
  ReferenceConfig reference;
  std::vector<double> c;  //!< c₀ … c_{rz−1} of φ₁
  std::vector<double> k;  //!< K₁ … K_{rx−1} of Eq. (27)
  BacksteppingForm form = BacksteppingForm::textbook;
  ChannelLawConfig laws;
  double actuator_time_constant_s = 0.0;  //!< T of the actuator's lag T·u̇ = u_c − u; 0: none
  ChainSensorConfig sensors{};
  ChainEstimatorConfig estimator{};

  bool operator==(const ChainChannelConfig&) const = default;
};

//! Declares a chain channel's keys; `units` those of its reference, `channel` its table's name.
inline void describe(schema::Visitor& v, ChainChannelConfig& c, const ReferenceUnits& units,
                     std::string_view channel, std::size_t rz, std::size_t rx) {
  describe_reference(v, c.reference, units, channel);
  v.numbers("c", c.c,
            {"1/s^(rz-i)", schema::kPositive,
             "phi_1 asks z1~^(rz) = -sum c_i z1~^(i): c_0 ... c_(rz-1), a Hurwitz polynomial"});
  v.check(c.c.size() == rz, "c", "needs " + std::to_string(rz) + " values (one per z1 derivative)");
  v.numbers("k", c.k, {"1/s", schema::kPositive, "K_1 ... K_(rx-1) of Eq. (27)"});
  v.check(c.k.size() + 1 == rx, "k", "needs " + std::to_string(rx - 1) + " values");
  schema::choice(v, "form", c.form, kBacksteppingForms,
                 {"", {}, "the backstepping recursion: with or without the cross terms"});
  describe_laws(v, c.laws, "the channel's law", [](const LawInfo&, schema::Visitor&) {});
  v.number("actuator_time_constant_s", c.actuator_time_constant_s,
           {"s", schema::kNonNegative,
            "first-order lag of the actuator, T*u' = u_c - u (after the limit); 0 = none"});
  const std::size_t n = rz + rx;
  v.table("sensors", "what the law's measurement of the state is",
          [&](schema::Visitor& t) { describe(t, c.sensors, n); });
  v.table("estimator", "the stage between the sensors and the law",
          [&](schema::Visitor& t) { describe(t, c.estimator, n); });
}

//! The surface gains of a chain channel (its c and k, checked by ChainSurface).
[[nodiscard]] inline ChainSurfaceGains surface_gains(const ChainChannelConfig& c) {
  ChainSurfaceGains g;
  for (std::size_t i = 0; i < c.c.size() && i < g.c.size(); ++i)
    g.c[i] = c.c[i];
  for (std::size_t j = 0; j < c.k.size() && j < g.k.size(); ++j)
    g.k[j] = c.k[j];
  g.form = c.form;
  return g;
}

//! [acceptance] of a chain plant: |z₁d − z₁| within `tolerance` once settled.
struct ChainAcceptanceConfig {
  double tolerance = 0.01;
  double settle_s = schema::kInf;
  double hold_s = 0;  //!< each plant states its own (a quarter of its shipped run)

  bool operator==(const ChainAcceptanceConfig&) const = default;
};

inline void describe(schema::Visitor& v, ChainAcceptanceConfig& a, std::string_view unit,
                     std::string_view output) {
  const std::string key = "tolerance_" + std::string(unit);
  const std::string doc = "|reference - " + std::string(output) + "| allowed once settled";
  v.number(key, a.tolerance, {unit, schema::kPositive, doc});
  schema::describe_acceptance_window(v, a.settle_s, a.hold_s);
}

}  // namespace afsmc::chain
