#pragma once

#include <string>
#include <vector>

#include "afsmc/laws/logged_law.hpp"
#include "afsmc/math/angle.hpp"
#include "afsmc/reference/reference_signal.hpp"
#include "plants/remus100/config.hpp"
#include "plants/remus100/nomoto_model.hpp"
#include "plants/remus100/reduced_yaw_model.hpp"
#include "plants/remus100/sensor_noise.hpp"
#include "plants/remus100/surfaces.hpp"

namespace afsmc::plants::remus100 {

//! The REMUS heading channel: ψ driven by the rudders δr, fully actuated. Sliding laws get the
//! surface Eq. (86) s_y = λ·ψ̃ + r̃ (ψ̃ = ssa(ψ_d − ψ), r̃ = ψ̇_d − r); attitude laws the error ψ̃,
//! its rate r̃ and ψ̈_d. The model-based laws use the Nomoto reduction of the nominal Eq. (81)
//! (plant/nomoto_model.hpp): it needs no sway velocity, which in a current is measured over
//! ground, not relative to the water as Eq. (81) needs.
class HeadingChannel {
 public:
  //! `u0` is the design speed of the nominal models (the depth surface's u0). Throws
  //! ParameterError naming the key of [heading] at fault.
  HeadingChannel(const HeadingConfig& c, const Remus100Coefficients& nominal, double u0,
                 double fin_limit)
      : surface_(yaw_surface(c.lambda)),
        nomoto_(fit_nomoto(ReducedYawModel(nominal, u0))),
        law_(make_law(c.laws,
                      {fin_limit, ReducedYawModel(nominal, u0).input_gain()[1] < 0.0 ? 1.0 : -1.0,
                       true}),
             "yaw") {}

  //! The command for [t_k, t_k + Ts) from the measurement and the heading reference at t_k.
  LawOutput step(const Measurement& m, const ReferenceSample& psi_ref, double Ts) noexcept {
    const double s = surface_(yaw_errors(psi_ref.value, m.psi, psi_ref.rate, m.r));
    const auto nominal = [&]() noexcept {
      // ṡ_y = λ·(r_d − r) + ṙ_d − ṙ, ṙ = (K·δr − r)/T.
      const double lambda = surface_.coefficients[0];
      return ChannelNominal{
          {-lambda * m.r - nomoto_.drift(m.r) + (lambda * psi_ref.rate + psi_ref.acceleration),
           -nomoto_.input_gain()},
          {nomoto_.drift(m.r), nomoto_.input_gain()}};
    };
    return law_.step({s, ssa(psi_ref.value - m.psi), psi_ref.rate - m.r, psi_ref.acceleration,
                      NominalModel(nominal)},
                     Ts);
  }

  void columns(std::vector<std::string>& names) const { law_.columns(names); }
  void log(double*& row) const noexcept { law_.log(row); }
  void report(ReportSink& sink) const { law_.report(sink); }
  [[nodiscard]] const LoggedLaw& law() const noexcept { return law_; }

 private:
  LinearSurface surface_;
  NomotoModel nomoto_;
  LoggedLaw law_;
};

}  // namespace afsmc::plants::remus100
