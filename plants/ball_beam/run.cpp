// The one translation unit that instantiates the ball_beam loop.
#include "plants/ball_beam/run.hpp"

#include "plants/ball_beam/plant.hpp"

namespace afsmc::plants::ball_beam {

std::unique_ptr<sim::Run> BallBeamPlant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return ball_beam::make_run(c, s);
}

}  // namespace afsmc::plants::ball_beam
