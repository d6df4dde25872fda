#pragma once

#include <memory>
#include <string_view>

#include "afsmc/plant_list.hpp"
#include "plants/reaction_wheel/config.hpp"

namespace afsmc::plants::reaction_wheel {

//! The reaction wheel pendulum as a plant a scenario flies (`plant = "reaction_wheel"`).
struct ReactionWheelPlant {
  static constexpr std::string_view name = "reaction_wheel";
  static constexpr std::string_view doc =
      "the reaction wheel pendulum, upright by a wheel's torque (Spong et al. 2001)";
  using Config = ReactionWheelConfig;

  [[nodiscard]] static ChannelReferences references(const Config& c) {
    return channel_references(c);
  }
  //! The run (run.hpp); defined in run.cpp, the one translation unit that compiles its loop.
  [[nodiscard]] static std::unique_ptr<sim::Run> make_run(const Config& c,
                                                          const sim::SimulationConfig& s);
};

}  // namespace afsmc::plants::reaction_wheel
