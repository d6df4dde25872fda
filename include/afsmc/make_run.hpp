#pragma once

#include <memory>

#include "afsmc/benchmarks/ball_beam_run.hpp"
#include "afsmc/benchmarks/cart_pole_run.hpp"
#include "afsmc/benchmarks/tora_run.hpp"
#include "afsmc/remus/assemble.hpp"
#include "afsmc/scenario.hpp"
#include "afsmc/sim/run.hpp"

namespace afsmc {

//! The run a scenario describes, whatever its plant, ready to fly. Throws ParameterError naming
//! the scenario key at fault (e.g. "depth.afsmc.alpha1") for a value the core rejects.
[[nodiscard]] inline std::unique_ptr<sim::Run> make_run(const Scenario& s) {
  return std::visit(
      [&](const auto& plant) -> std::unique_ptr<sim::Run> {
        using Config = std::decay_t<decltype(plant)>;
        if constexpr (std::is_same_v<Config, remus::RemusConfig>) {
          using Run = sim::LoopRun<remus::Vehicle, remus::Autopilot>;
          const remus::AcceptanceConfig& a = plant.acceptance;
          return std::make_unique<Run>(
              remus::make_loop(plant, s.simulation),
              sim::AcceptanceSpec{{a.depth_tolerance_m, a.heading_tolerance_deg}, a.settle_s, {}});
        } else {
          return make_run(plant, s.simulation);  // the plant's own, found by ADL
        }
      },
      s.config);
}

}  // namespace afsmc
