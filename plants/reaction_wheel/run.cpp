// The one translation unit that instantiates the reaction wheel pendulum's loop.
#include "plants/reaction_wheel/run.hpp"

#include "plants/reaction_wheel/plant.hpp"

namespace afsmc::plants::reaction_wheel {

std::unique_ptr<sim::Run> ReactionWheelPlant::make_run(const Config& c,
                                                       const sim::SimulationConfig& s) {
  return reaction_wheel::make_run(c, s);
}

}  // namespace afsmc::plants::reaction_wheel
