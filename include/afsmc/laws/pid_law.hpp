#pragma once

#include <string>
#include <vector>

#include "afsmc/control/pid_channel.hpp"
#include "afsmc/laws/law.hpp"

namespace afsmc {

//! [CHANNEL.pid]: a PID in the standard form u = −d·Kp·(e + Td·ė + (1/Ti)·∫e dt)
//! (control/pid_channel.hpp), on the error of the output the actuator drives.
struct PidConfig {
  double kp = 1.0;
  double td_s = 0.0;
  double ti_s = schema::kInf;

  bool operator==(const PidConfig&) const = default;
};

inline void describe(schema::Visitor& v, PidConfig& c) {
  v.number("kp", c.kp, {"unit of u per unit of e", schema::kPositive, "proportional gain Kp"});
  v.number("td_s", c.td_s, {"s", schema::kNonNegative, "derivative time Td"});
  v.number("ti_s", c.ti_s,
           {"s", schema::kPositiveOrInf, "integral time Ti; inf = no integral action"});
}

//! A PID on the driven output's error (attitude kind: with an outer loop in an under-actuated
//! channel it tracks θ_d). The control direction d comes from the channel's nominal model.
class PidLaw : public NoLogColumns {
 public:
  using Config = PidConfig;
  static constexpr LawInfo info{"pid", LawKind::attitude,
                                "PID in the standard form on the driven output's error"};

  PidLaw(const Config& c, const LawContext& context)
      : params_{c.kp, c.td_s, c.ti_s, context.direction, context.u_max} {
    renamed("", {{"td", "td_s"}, {"ti", "ti_s"}}, [&] { params_.validate(); });
  }

  LawOutput step(const LawInput& in, double Ts) noexcept {
    const PidOutput out = afsmc::step(params_, state_, in.error, in.error_rate, Ts);
    return {out.u, out.u_unsaturated};
  }

  void report(ReportSink& r) const {
    r.number("kp", params_.kp);
    r.number("td_s", params_.td);
    r.number("ti_s", params_.ti);
    r.number("direction", params_.direction);
    r.number("final_integral", state_.integral);
  }

 private:
  PidParameters params_;
  PidState state_;
};

}  // namespace afsmc
