#pragma once

#include "afsmc/sim/acceptance_monitor.hpp"
#include "afsmc/sim/run.hpp"

namespace afsmc::io {

using sim::Acceptance;
using sim::ChannelAcceptance;

//! The acceptance of a run (sim::AcceptanceSpec, judged as it was logged: sim::AcceptanceMonitor).
[[nodiscard]] inline Acceptance evaluate_acceptance(const sim::Run& run) {
  return run.acceptance();
}

}  // namespace afsmc::io
