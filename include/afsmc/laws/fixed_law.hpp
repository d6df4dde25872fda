#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "afsmc/laws/law.hpp"
#include "afsmc/math/angle.hpp"

namespace afsmc {

//! [CHANNEL.fixed]: a constant actuator command (open-loop runs), in the actuator's scenario
//! unit: degrees for an angle (a fin), its SI unit otherwise (N, N·m).
struct FixedConfig {
  double command = 0.0;

  bool operator==(const FixedConfig&) const = default;
};

inline void describe(schema::Visitor& v, FixedConfig& c) {
  v.number("command", c.command,
           {"deg or the actuator's unit", schema::kAnyFinite,
            "the constant command: degrees for a fin, N or N·m for a force or torque (within the "
            "actuator limit)"});
}

//! A constant command, open loop.
class FixedLaw : public NoLogColumns {
 public:
  using Config = FixedConfig;
  static constexpr LawInfo info{"fixed", LawKind::sliding, "a constant command (open loop)"};

  FixedLaw(const Config& c, const LawContext& context)
      : command_(context.angle ? deg2rad(c.command) : c.command) {
    require(std::abs(command_) <= context.u_max, "command",
            "exceeds the actuator limit of " +
                std::to_string(context.angle ? rad2deg(context.u_max) : context.u_max) +
                (context.angle ? " deg" : " (the actuator's unit)"));
  }

  LawOutput step(const LawInput& /*in*/, double /*Ts*/) noexcept { return {command_, command_}; }

  //! The command in the actuator's SI unit (rad for a fin).
  void report(ReportSink& r) const { r.number("command_si", command_); }

 private:
  double command_;
};

}  // namespace afsmc
