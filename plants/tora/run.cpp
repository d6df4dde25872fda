// The one translation unit that instantiates the tora loop.
#include "plants/tora/run.hpp"

#include "plants/tora/plant.hpp"

namespace afsmc::plants::tora {

std::unique_ptr<sim::Run> ToraPlant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return tora::make_run(c, s);
}

}  // namespace afsmc::plants::tora
