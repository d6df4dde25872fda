// The one translation unit that instantiates the remus100 loop.
#include "plants/remus100/assemble.hpp"
#include "plants/remus100/plant.hpp"

namespace afsmc::plants::remus100 {

std::unique_ptr<sim::Run> Remus100Plant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return plants::remus100::make_run(c, s);
}

}  // namespace afsmc::plants::remus100
