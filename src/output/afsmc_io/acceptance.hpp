#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "afsmc/sim/acceptance_monitor.hpp"
#include "afsmc/sim/run.hpp"

namespace afsmc::io {

using sim::Acceptance;
using sim::ChannelAcceptance;

//! The acceptance of a run (sim::AcceptanceSpec, judged as it was logged: sim::AcceptanceMonitor).
[[nodiscard]] inline Acceptance evaluate_acceptance(const sim::Run& run) {
  return run.acceptance();
}

//! Where a tolerance is judged, in words, for the tables' notes: "over the last 50 s of each
//! steady stretch of the reference" (AcceptanceSpec: hold_s, settle_s).
[[nodiscard]] inline std::string judged_window_words(const Acceptance& a) {
  const auto seconds = [](double s) {
    char b[32];
    std::snprintf(b, sizeof b, "%g s", s);
    return std::string(b);
  };
  const bool settle = std::isfinite(a.settle_s);
  if (a.hold_s > 0 && settle)
    return "over the last " + seconds(a.hold_s) +
           " of each steady stretch of its reference, or from " + seconds(a.settle_s) +
           " after the stretch begins if that is earlier";
  if (a.hold_s > 0)
    return "over the last " + seconds(a.hold_s) + " of each steady stretch of its reference";
  if (settle)
    return "from " + seconds(a.settle_s) + " after each steady stretch of its reference begins";
  return "at the last sample of each steady stretch of its reference";
}

}  // namespace afsmc::io
