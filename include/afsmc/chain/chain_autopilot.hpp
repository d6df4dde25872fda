#pragma once

#include <array>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/chain/chain_config.hpp"
#include "afsmc/laws/logged_law.hpp"
#include "afsmc/surface/chain_surface.hpp"

namespace afsmc::chain {

//! The autopilot of a chain plant (a sim::Autopilot of ChainPlant): one channel whose sliding
//! variable is the nonlinear backstepping surface of the nominal chain C (Eq. (31)), and whose
//! model-based laws get ṡ = drift + gain·u of Eq. (32) from it. Attitude laws (PID, integral
//! SMC) regulate the first backstepping error e₁ = x̃₁ − φ₁ instead (Eq. (21)): φ₁ is their
//! outer loop. Logs the law's columns and x₁ as φ₁ asks it (`<x₁>_d` = −φ₁, since x̃₁ = −x₁).
template <ChainModel C>
class ChainAutopilot {
 public:
  //! `suffix` names the law's columns (s_SUFFIX …), `x1_column` the driven output's column.
  ChainAutopilot(ChainSurface<C> surface, ChannelLaw law, std::string suffix, std::string x1_column,
                 std::string s_unit)
      : surface_(std::move(surface)),
        law_(std::move(law), std::move(suffix)),
        x1_column_(std::move(x1_column)),
        s_unit_(std::move(s_unit)) {}

  double step(double /*t*/, const std::array<double, C::N>& q, std::span<const ReferenceSample> r,
              double Ts) noexcept {
    last_ = surface_.evaluate(q, r[0]);
    const auto nominal = [&]() noexcept {
      return ChannelNominal{{last_.drift, last_.gain}, {last_.x_drift, last_.x_gain}};
    };
    return law_.step({last_.s, last_.e1, last_.e1_rate, 0.0, NominalModel(nominal)}, Ts).u;
  }

  void columns(std::vector<std::string>& names) const {
    law_.columns(names);
    names.push_back(x1_column_ + "_d");
  }
  void log(double*& row) const noexcept {
    law_.log(row);
    *row++ = -last_.phi1;
  }
  void report(std::size_t /*c*/, ReportSink& sink) const {
    law_.report(sink);
    sink.begin_object("surface");
    sink.text("form", kBacksteppingForms.name(surface_.gains().form));
    sink.numbers("c", std::span<const double>(surface_.gains().c.data(), C::rz));
    sink.numbers("k", std::span<const double>(surface_.gains().k.data(), C::rx - 1));
    sink.number("g1_at_equilibrium", surface_.g1_at_equilibrium());
    sink.end_object();
  }

  [[nodiscard]] sim::SlidingSample sliding(std::size_t /*c*/) const noexcept {
    return law_.sliding();
  }
  [[nodiscard]] sim::SlidingSpec sliding_spec(std::size_t /*c*/) const {
    return law_.sliding_spec(s_unit_);
  }
  //! Its law and its columns by role (sim::Run::law).
  [[nodiscard]] sim::LawSummary law_summary(std::size_t /*c*/) const { return law_.summary(); }

  [[nodiscard]] const ChainSurface<C>& surface() const noexcept { return surface_; }
  [[nodiscard]] const LoggedLaw& law() const noexcept { return law_; }

 private:
  ChainSurface<C> surface_;
  LoggedLaw law_;
  std::string x1_column_;
  std::string s_unit_;
  ChainSample last_;
};

}  // namespace afsmc::chain
