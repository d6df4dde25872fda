#pragma once

#include <string>
#include <vector>

#include "afsmc/control/integral_smc_channel.hpp"
#include "afsmc/laws/law.hpp"

namespace afsmc {

//! [CHANNEL.integral_smc]: Fossen's integral sliding mode law on the nominal model of the driven
//! output (control/integral_smc_channel.hpp).
struct IntegralSmcConfig {
  double lambda = 1.0;
  double k_d = 2.0;
  double k_sigma = 0.05;
  double boundary_layer = 0.1;
  bool anti_windup = true;

  bool operator==(const IntegralSmcConfig&) const = default;
};

inline void describe(schema::Visitor& v, IntegralSmcConfig& c) {
  v.number("lambda", c.lambda,
           {"1/s", schema::kPositive, "double pole -lambda of the error dynamics on sigma = 0"});
  v.number("k_d", c.k_d, {"1/s", schema::kNonNegative, "linear decay rate K_d of sigma"});
  v.number("k_sigma", c.k_sigma, {"rad/s2", schema::kNonNegative, "switching gain K_sigma"});
  v.number("boundary_layer", c.boundary_layer,
           {"rad/s", schema::kNonNegative, "phi: sat(sigma/phi) replaces sgn(sigma); 0 = sgn"});
  v.boolean("anti_windup", c.anti_windup,
            {"", {}, "freeze the integral while the command saturates in its direction"});
}

//! Fossen's integral SMC on the driven output (attitude kind: tracks θ_d in an under-actuated
//! channel), with the channel's nominal attitude model.
class IntegralSmcLaw : public NoLogColumns {
 public:
  using Config = IntegralSmcConfig;
  static constexpr LawInfo info{"integral_smc", LawKind::attitude,
                                "Fossen's integral sliding mode control on the nominal model"};

  IntegralSmcLaw(const Config& c, const LawContext& context)
      : params_{c.lambda, c.k_d, c.k_sigma, c.boundary_layer, c.anti_windup, context.u_max} {
    params_.validate();
  }

  LawOutput step(const LawInput& in, double Ts) noexcept {
    const NominalAttitudeDynamics model = in.nominal().attitude;
    const IntegralSmcOutput out =
        afsmc::step(params_, state_, {in.error, in.error_rate, in.desired_acceleration}, model, Ts);
    return {out.u, out.u_unsaturated};
  }

  void report(ReportSink& r) const {
    r.number("lambda", params_.lambda);
    r.number("k_d", params_.k_d);
    r.number("k_sigma", params_.k_sigma);
    r.number("boundary_layer", params_.boundary_layer);
    r.boolean("anti_windup", params_.anti_windup);
    r.number("final_integral", state_.integral);
  }

 private:
  IntegralSmcParameters params_;
  IntegralSmcState state_;
};

}  // namespace afsmc
