#pragma once

#include <cstddef>
#include <memory>

#include "afsmc/scenario.hpp"
#include "afsmc/sim/run.hpp"

namespace afsmc {

//! The run a scenario describes, whatever its plant, ready to fly: its plant's make_run (each
//! compiled once, in plants/NAME/run.cpp; link afsmc::runs). Throws ParameterError naming the
//! scenario key at fault (e.g. "depth.afsmc.alpha1") for a value the core rejects.
[[nodiscard]] inline std::unique_ptr<sim::Run> make_run(const Scenario& s) {
  return Plants::visit(s.config.index(), [&](auto plant) -> std::unique_ptr<sim::Run> {
    using P = decltype(plant);
    return P::make_run(std::get<typename P::Config>(s.config), s.simulation);
  });
}

}  // namespace afsmc
