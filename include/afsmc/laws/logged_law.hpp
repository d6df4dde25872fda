#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/laws/builtin_laws.hpp"
#include "afsmc/sim/law_summary.hpp"
#include "afsmc/sim/sliding_diagnostics.hpp"

namespace afsmc {

//! A channel's law and what every channel logs of it, whatever the plant: the sliding variable
//! s_SUFFIX it was given, V_s = ½s² of it (v_SUFFIX: the measurable part of Eq. (57)), then
//! the law's own columns (κ̂ and B̂ for AFSMC). SUFFIX names the
//! channel's surface ("pitch", "yaw").
class LoggedLaw {
 public:
  //! The band of s the diagnostics use where the law has none of its own (sim::SlidingSpec).
  static constexpr double kDefaultSlidingBand = 0.05;

  LoggedLaw(ChannelLaw law, std::string suffix)
      : law_(std::move(law)), suffix_(std::move(suffix)) {}

  //! Runs the law on `in` over Ts and remembers what is logged.
  LawOutput step(const LawInput& in, double Ts) noexcept {
    s_ = in.s;
    const LawOutput out = afsmc::step(law_, in, Ts);
    clipped_ = out.u != out.u_unsaturated;
    return out;
  }

  //! The last step, for the sliding diagnostics.
  [[nodiscard]] sim::SlidingSample sliding() const noexcept {
    return {s_, adapted_switching_gain(law_), clipped_};
  }
  //! The law's band of s (its boundary layer, its dead zone), else kDefaultSlidingBand.
  [[nodiscard]] sim::SlidingSpec sliding_spec(std::string unit) const {
    const LawBand b = sliding_band(law_);
    if (b.width > 0.0) return {b.width, std::string(b.source), std::move(unit)};
    return {kDefaultSlidingBand, "default", std::move(unit)};
  }

  void columns(std::vector<std::string>& names) const {
    names.push_back(sliding_column());
    names.push_back(lyapunov_column());
    afsmc::columns(law_, names, suffix_);
  }
  //! What it is and logs, by role (sim::Run::law).
  [[nodiscard]] sim::LawSummary summary() const {
    sim::LawSummary s;
    s.controller = info(law_).name;
    s.sliding = sliding_column();
    s.lyapunov = lyapunov_column();
    afsmc::summary(law_, s, suffix_);
    return s;
  }
  void log(double*& row) const noexcept {
    *row++ = s_;
    *row++ = 0.5 * s_ * s_;
    afsmc::log(law_, row);
  }
  //! "controller": the law's name, then the law's own report.
  void report(ReportSink& sink) const {
    sink.text("controller", info(law_).name);
    afsmc::report(law_, sink);
  }

  [[nodiscard]] const ChannelLaw& law() const noexcept { return law_; }
  [[nodiscard]] LawKind kind() const noexcept { return info(law_).kind; }

 private:
  [[nodiscard]] std::string sliding_column() const { return "s_" + suffix_; }
  [[nodiscard]] std::string lyapunov_column() const { return "v_" + suffix_; }

  ChannelLaw law_;
  std::string suffix_;
  double s_ = std::numeric_limits<double>::quiet_NaN();
  bool clipped_ = false;
};

}  // namespace afsmc
