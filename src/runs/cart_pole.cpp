// The one translation unit that instantiates the cart_pole loop.
#include "afsmc/benchmarks/cart_pole_plant.hpp"
#include "afsmc/benchmarks/cart_pole_run.hpp"

namespace afsmc::benchmarks {

std::unique_ptr<sim::Run> CartPolePlant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return benchmarks::make_run(c, s);
}

}  // namespace afsmc::benchmarks
