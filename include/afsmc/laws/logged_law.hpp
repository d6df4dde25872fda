#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/laws/builtin_laws.hpp"

namespace afsmc {

//! A channel's law and what every channel logs of it, whatever the plant: the sliding variable
//! s_SUFFIX it was given, then the law's own columns (κ̂ and B̂ for AFSMC). SUFFIX names the
//! channel's surface ("pitch", "yaw").
class LoggedLaw {
 public:
  LoggedLaw(ChannelLaw law, std::string suffix)
      : law_(std::move(law)), suffix_(std::move(suffix)) {}

  //! Runs the law on `in` over Ts and remembers what is logged.
  LawOutput step(const LawInput& in, double Ts) noexcept {
    s_ = in.s;
    return afsmc::step(law_, in, Ts);
  }

  void columns(std::vector<std::string>& names) const {
    names.push_back("s_" + suffix_);
    afsmc::columns(law_, names, suffix_);
  }
  void log(double*& row) const noexcept {
    *row++ = s_;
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
  ChannelLaw law_;
  std::string suffix_;
  double s_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace afsmc
