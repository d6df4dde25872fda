#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "afsmc/schema/schema.hpp"

namespace afsmc::chain {

//! [<channel>.sensors] of a chain plant: a noisy measurement of the whole state, sampled at a
//! stated rate.
struct ChainSensorConfig {
  std::vector<double> noise;  //!< σ per state, in the state's units; empty: exact
  double rate_hz = 0.0;       //!< the sensors' sample rate; 0: every control period

  bool operator==(const ChainSensorConfig&) const = default;
};

//! Declares `key`, a list of one non-negative value per state (n of them) or none.
inline void describe_per_state(schema::Visitor& v, std::string_view key,
                               std::vector<double>& values, std::size_t n, std::string_view unit,
                               std::string_view doc) {
  v.numbers(key, values, {unit, schema::kNonNegative, doc});
  v.check(values.empty() || values.size() == n, key,
          "needs " + std::to_string(n) + " values (one per state) or none");
}

inline void describe(schema::Visitor& v, ChainSensorConfig& c, std::size_t n) {
  describe_per_state(v, "noise", c.noise, n, "state",
                     "standard deviation of each state's measurement noise, in the order and "
                     "units of the state's columns (docs/plants.md); empty: the state measured "
                     "exactly");
  v.number("rate_hz", c.rate_hz,
           {"Hz", schema::kNonNegative,
            "the sensors' sample rate, the reading held in between (its period an integer "
            "multiple of the control period); 0: every control period"});
}

//! What a chain plant's law flies on: the measurement, or a Kalman filter's estimate.
enum class ChainEstimatorKind { pass_through, kalman };

inline constexpr std::array kChainEstimatorKindValues{ChainEstimatorKind::pass_through,
                                                      ChainEstimatorKind::kalman};
inline constexpr std::array<schema::Choice, 2> kChainEstimatorKindChoices{{
    {"pass_through", "the law flies on the measurement"},
    {"kalman",
     "a linear Kalman filter on the nominal model linearized at the origin, its measurement "
     "noise that of [sensors]"},
}};
inline constexpr schema::Choices<ChainEstimatorKind> kChainEstimatorKinds{
    kChainEstimatorKindValues, kChainEstimatorKindChoices};

//! [<channel>.estimator] of a chain plant.
struct ChainEstimatorConfig {
  ChainEstimatorKind kind = ChainEstimatorKind::pass_through;
  std::vector<double> process_noise;  //!< per state, σ of the white noise on its derivative

  bool operator==(const ChainEstimatorConfig&) const = default;
};

inline void describe(schema::Visitor& v, ChainEstimatorConfig& c, std::size_t n) {
  schema::choice(v, "kind", c.kind, kChainEstimatorKinds,
                 {"", {}, "what the law flies on (the measurement or an estimate)"});
  describe_per_state(v, "process_noise", c.process_noise, n, "state/sqrt(s)",
                     "kalman: per state, the intensity of the white noise on its derivative (the "
                     "model's error), in the state's unit per second per sqrt(s)");
  v.check(c.kind != ChainEstimatorKind::kalman || c.process_noise.size() == n, "process_noise",
          "kalman needs " + std::to_string(n) + " values (one per state)");
}

}  // namespace afsmc::chain
