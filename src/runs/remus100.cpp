// The one translation unit that instantiates the remus100 loop.
#include "afsmc/remus/assemble.hpp"
#include "afsmc/remus/plant.hpp"

namespace afsmc::remus {

std::unique_ptr<sim::Run> Remus100Plant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return remus::make_run(c, s);
}

}  // namespace afsmc::remus
