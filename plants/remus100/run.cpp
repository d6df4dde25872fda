// The one translation unit that instantiates the REMUS loop (and solves its trim).
#include "plants/remus100/assemble.hpp"
#include "plants/remus100/plant.hpp"
#include "plants/remus100/trim_report.hpp"

template class afsmc::sim::SampledLoop<afsmc::plants::remus100::Vehicle,
                                       afsmc::plants::remus100::Autopilot,
                                       afsmc::plants::remus100::NavigationFilter>;

namespace afsmc::plants::remus100 {

std::unique_ptr<sim::Run> Remus100Plant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return plants::remus100::make_run(c, s);
}

std::string Remus100Plant::trim(const Config& c) {
  return trim_report(c);
}

}  // namespace afsmc::plants::remus100
