#pragma once

#include <memory>
#include <string_view>

#include "afsmc/benchmarks/tora_config.hpp"
#include "afsmc/plant_list.hpp"

namespace afsmc::benchmarks {

//! The TORA as a plant a scenario flies (`plant = "tora"`).
struct ToraPlant {
  static constexpr std::string_view name = "tora";
  static constexpr std::string_view doc =
      "TORA, a platform's oscillation damped through a rotor (Bupp et al. 1998)";
  using Config = ToraConfig;

  [[nodiscard]] static ChannelReferences references(const Config& c) {
    return channel_references(c);
  }
  //! The run (tora_run.hpp); defined in src/runs/.
  [[nodiscard]] static std::unique_ptr<sim::Run> make_run(const Config& c,
                                                          const sim::SimulationConfig& s);
};

}  // namespace afsmc::benchmarks
