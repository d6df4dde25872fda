#pragma once

#include <memory>
#include <string_view>

#include "afsmc/plant_list.hpp"
#include "plants/tora/config.hpp"

namespace afsmc::plants::tora {

//! The TORA as a plant a scenario flies (`plant = "tora"`).
struct ToraPlant {
  static constexpr std::string_view name = "tora";
  static constexpr std::string_view doc =
      "TORA, a platform's oscillation damped through a rotor (Bupp et al. 1998)";
  using Config = ToraConfig;

  [[nodiscard]] static ChannelReferences references(const Config& c) {
    return channel_references(c);
  }
  //! The run (run.hpp); defined in run.cpp, the one translation unit that compiles its loop.
  [[nodiscard]] static std::unique_ptr<sim::Run> make_run(const Config& c,
                                                          const sim::SimulationConfig& s);
};

}  // namespace afsmc::plants::tora
