#pragma once

#include <concepts>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "afsmc/control/integral_smc_channel.hpp"
#include "afsmc/control/smc_channel.hpp"
#include "afsmc/report_sink.hpp"
#include "afsmc/schema/schema.hpp"

//! Channel laws: what a channel of an autopilot runs every control period. A law is a value type
//! with parameters and state that turns one sample (the sliding variable, the tracking error of
//! the output it drives, the nominal model) into one command. The built-in laws are listed in
//! laws/builtin_laws.hpp; a user's law satisfies the same concept and is registered at run time
//! (laws/law_registry.hpp). Channels (e.g. plants/remus100/depth_channel.hpp) know their plant;
//! laws do not.
namespace afsmc {

//! What a law needs from its channel.
enum class LawKind {
  sliding,   //!< the sliding variable s of the channel's surface (AFSMC, SMC, super-twisting …)
  attitude,  //!< the error of the output the actuator drives, e.g. θ_d − θ (PID, integral SMC):
             //!< an under-actuated channel runs an outer loop that makes θ_d (successive loops)
};

//! A law's name (the scenario's `controller = "…"`), kind and one-line doc.
struct LawInfo {
  std::string_view name;
  LawKind kind = LawKind::sliding;
  std::string_view doc;
};

//! The channel's nominal models at the sample: ṡ ≈ drift + gain·u (model-based SMC, Eq. (6));
//! ẍ = f + g·u for the driven output x (integral SMC).
struct ChannelNominal {
  NominalSlidingDynamics sliding;
  NominalAttitudeDynamics attitude;
};

//! The nominal models, evaluated only when a law asks for them: a non-owning reference to a
//! callable that returns ChannelNominal (it must outlive the step). Allocates nothing.
class NominalModel {
 public:
  NominalModel() = default;
  template <class F>
  requires(!std::same_as<std::remove_cvref_t<F>, NominalModel>) explicit NominalModel(
      const F& f) noexcept
      : self_(&f), eval_([](const void* s) noexcept { return (*static_cast<const F*>(s))(); }) {}

  [[nodiscard]] ChannelNominal operator()() const noexcept {
    return eval_ != nullptr ? eval_(self_) : ChannelNominal{};
  }

 private:
  const void* self_ = nullptr;
  ChannelNominal (*eval_)(const void*) noexcept = nullptr;
};

//! One sample of a channel, measured (after sensor noise) at t_k, in SI units and radians.
struct LawInput {
  double s = 0;  //!< sliding variable of the channel's surface (e.g. Eq. (80) or Eq. (86))
  double error = 0;  //!< e = x_d − x of the output the actuator drives (θ_d − θ, ssa(ψ_d − ψ))
  double error_rate = 0;            //!< ė = ẋ_d − ẋ, from the measured rate
  double desired_acceleration = 0;  //!< ẍ_d
  NominalModel nominal;             //!< the nominal models at the sample
};

//! One step's command and what is logged of it.
struct LawOutput {
  double u = 0;              //!< command for [t_k, t_k + Ts), saturated to ±u_max
  double u_unsaturated = 0;  //!< before the saturation (for an outer loop's anti-windup)
};

//! What a channel tells a law when it is built.
struct LawContext {
  double u_max = std::numeric_limits<double>::infinity();  //!< actuator amplitude limit > 0
  //! d = sgn(∂ẍ/∂u) of the channel's nominal model (for laws that take it from the model).
  double direction = 1.0;
  //! The actuator is an angle in rad (a fin): its scenario values are in degrees.
  bool angle = false;
};

//! The columns of a law that logs nothing of its own (a base of such laws).
struct NoLogColumns {
  void columns(std::vector<std::string>& /*names*/, std::string_view /*suffix*/) const {}
  void log(double*& /*row*/) const noexcept {}
};

//! A channel law. `Config` is the law's scenario table ([CHANNEL.NAME]), declared once by
//! `describe(schema::Visitor&, Config&)`; the law is built from it and the channel's context
//! (throwing ParameterError that names the Config key at fault); `step` runs once per control
//! period and allocates nothing; `columns`/`log` add the law's own trajectory columns (named
//! with the channel's `suffix`, e.g. "b_pitch_0"); `report` writes its parameters and final
//! state.
template <class L>
concept ChannelLawType = requires(L& law, const L& claw, const typename L::Config& config,
                                  const LawContext& context, const LawInput& in, double Ts,
                                  std::vector<std::string>& names, std::string_view suffix,
                                  double*& row, ReportSink& sink) {
  { L::info } -> std::convertible_to<const LawInfo&>;
  L(config, context);
  { law.step(in, Ts) }
  noexcept->std::same_as<LawOutput>;
  claw.columns(names, suffix);
  { claw.log(row) }
  noexcept;
  claw.report(sink);
}
&&requires(schema::Visitor& v, typename L::Config& c) {
  describe(v, c);
};

}  // namespace afsmc
