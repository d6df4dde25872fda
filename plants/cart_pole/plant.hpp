#pragma once

#include <memory>
#include <string_view>

#include "afsmc/plant_list.hpp"
#include "plants/cart_pole/config.hpp"

namespace afsmc::plants::cart_pole {

//! The cart–pole as a plant a scenario flies (`plant = "cart_pole"`).
struct CartPolePlant {
  static constexpr std::string_view name = "cart_pole";
  static constexpr std::string_view doc =
      "the cart-pole, cart position and upright pole by one force (Barto et al. 1983)";
  using Config = CartPoleConfig;

  [[nodiscard]] static ChannelReferences references(const Config& c) {
    return channel_references(c);
  }
  //! The run (run.hpp); defined in run.cpp, the one translation unit that compiles its loop.
  [[nodiscard]] static std::unique_ptr<sim::Run> make_run(const Config& c,
                                                          const sim::SimulationConfig& s);
};

}  // namespace afsmc::plants::cart_pole
