#pragma once

#include <memory>
#include <string_view>

#include "afsmc/plant_list.hpp"
#include "plants/ball_beam/config.hpp"

namespace afsmc::plants::ball_beam {

//! The ball and beam as a plant a scenario flies (`plant = "ball_beam"`).
struct BallBeamPlant {
  static constexpr std::string_view name = "ball_beam";
  static constexpr std::string_view doc =
      "the ball and beam, ball position by beam torque (Hauser et al. 1992)";
  using Config = BallBeamConfig;

  [[nodiscard]] static ChannelReferences references(const Config& c) {
    return channel_references(c);
  }
  //! The run (run.hpp); defined in run.cpp, the one translation unit that compiles its loop.
  [[nodiscard]] static std::unique_ptr<sim::Run> make_run(const Config& c,
                                                          const sim::SimulationConfig& s);
};

}  // namespace afsmc::plants::ball_beam
