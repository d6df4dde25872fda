// The one translation unit that instantiates the cart_pole loop.
#include "plants/cart_pole/run.hpp"

#include "plants/cart_pole/plant.hpp"

namespace afsmc::plants::cart_pole {

std::unique_ptr<sim::Run> CartPolePlant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return cart_pole::make_run(c, s);
}

}  // namespace afsmc::plants::cart_pole
