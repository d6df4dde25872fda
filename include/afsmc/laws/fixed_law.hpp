#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "afsmc/laws/law.hpp"
#include "afsmc/math/angle.hpp"

namespace afsmc {

//! [CHANNEL.fixed]: a constant actuator deflection (open-loop runs).
struct FixedConfig {
  double deflection_deg = 0.0;

  bool operator==(const FixedConfig&) const = default;
};

inline void describe(schema::Visitor& v, FixedConfig& c) {
  v.number("deflection_deg", c.deflection_deg,
           {"deg", schema::kAnyFinite, "the constant command (within the actuator limit)"});
}

//! A constant command, open loop.
class FixedLaw : public NoLogColumns {
 public:
  using Config = FixedConfig;
  static constexpr LawInfo info{"fixed", LawKind::sliding, "a constant command (open loop)"};

  FixedLaw(const Config& c, const LawContext& context) : deflection_(deg2rad(c.deflection_deg)) {
    require(std::abs(deflection_) <= context.u_max, "deflection_deg",
            "exceeds the actuator limit of " + std::to_string(rad2deg(context.u_max)) + " deg");
  }

  LawOutput step(const LawInput& /*in*/, double /*Ts*/) noexcept {
    return {deflection_, deflection_};
  }

  void report(ReportSink& r) const { r.number("deflection_rad", deflection_); }

 private:
  double deflection_;
};

}  // namespace afsmc
