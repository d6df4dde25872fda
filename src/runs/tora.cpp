// The one translation unit that instantiates the tora loop.
#include "afsmc/benchmarks/tora_plant.hpp"
#include "afsmc/benchmarks/tora_run.hpp"

namespace afsmc::benchmarks {

std::unique_ptr<sim::Run> ToraPlant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return benchmarks::make_run(c, s);
}

}  // namespace afsmc::benchmarks
