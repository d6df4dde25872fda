#pragma once

#include <memory>
#include <string_view>

#include "afsmc/benchmarks/cart_pole_config.hpp"
#include "afsmc/plant_list.hpp"

namespace afsmc::benchmarks {

//! The cart–pole as a plant a scenario flies (`plant = "cart_pole"`).
struct CartPolePlant {
  static constexpr std::string_view name = "cart_pole";
  static constexpr std::string_view doc =
      "the cart-pole, cart position and upright pole by one force (Barto et al. 1983)";
  using Config = CartPoleConfig;

  [[nodiscard]] static ChannelReferences references(const Config& c) {
    return channel_references(c);
  }
  //! The run (cart_pole_run.hpp); defined in src/runs/.
  [[nodiscard]] static std::unique_ptr<sim::Run> make_run(const Config& c,
                                                          const sim::SimulationConfig& s);
};

}  // namespace afsmc::benchmarks
