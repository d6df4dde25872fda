#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <variant>

#include "afsmc/plants.hpp"
#include "afsmc/schema/schema.hpp"
#include "afsmc/sim/simulation_config.hpp"

namespace afsmc {

//! A plant of the list afsmc::Plants, by its position in it (`plant = "…"`).
enum class PlantId : std::size_t {};

//! The id of plant P (a type of afsmc::Plants).
template <class P>
inline constexpr PlantId plant_id = PlantId{Plants::index_of<P>};

inline constexpr std::array<PlantId, Plants::size> kPlantIds = [] {
  std::array<PlantId, Plants::size> ids{};
  for (std::size_t i = 0; i < ids.size(); ++i)
    ids[i] = PlantId{i};
  return ids;
}();
inline constexpr schema::Choices<PlantId> kPlants{kPlantIds, Plants::choices};

//! The plant's part of a scenario: one alternative per plant of afsmc::Plants, in its order.
using PlantConfig = Plants::Config;

//! The defaults of `plant`'s part of a scenario.
[[nodiscard]] inline PlantConfig default_config(PlantId plant) {
  return Plants::visit(static_cast<std::size_t>(plant),
                       [](auto p) { return PlantConfig(typename decltype(p)::Config{}); });
}

//! Everything one run needs, as a scenario file says it: plain values in the units their keys
//! name; see the describe() of each part for the keys (docs/scenarios.md lists them all).
struct Scenario {
  std::string name;         //!< e.g. "paper-nominal"; names the output folder
  std::string description;  //!< free text
  PlantId plant{};          //!< the first of afsmc::Plants unless the file says otherwise
  sim::SimulationConfig simulation;
  PlantConfig config;  //!< the alternative of `plant`

  //! The configuration of plant P's part; std::bad_variant_access when `plant` is another.
  template <class P>
  [[nodiscard]] typename P::Config& config_of() {
    return std::get<typename P::Config>(config);
  }
  template <class P>
  [[nodiscard]] const typename P::Config& config_of() const {
    return std::get<typename P::Config>(config);
  }

  bool operator==(const Scenario&) const = default;
};

inline void describe(schema::Visitor& v, Scenario& s) {
  v.text("name", s.name, {"", {}, "the scenario's name (names the default output folder)"});
  v.text("description", s.description, {"", {}, "free text"});
  schema::choice(v, "plant", s.plant, kPlants, {"", {}, "the plant flown"});
  const auto index = static_cast<std::size_t>(s.plant);
  if (s.config.index() != index)  // the reader changed the plant: its defaults
    s.config = default_config(s.plant);
  v.table("simulation", "timing and seed of the run",
          [&](schema::Visitor& t) { describe(t, s.simulation); });
  std::visit([&](auto& plant) { describe(v, plant); }, s.config);
}

}  // namespace afsmc
