// The one translation unit that instantiates the ball_beam loop.
#include "afsmc/benchmarks/ball_beam_plant.hpp"
#include "afsmc/benchmarks/ball_beam_run.hpp"

namespace afsmc::benchmarks {

std::unique_ptr<sim::Run> BallBeamPlant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return benchmarks::make_run(c, s);
}

}  // namespace afsmc::benchmarks
