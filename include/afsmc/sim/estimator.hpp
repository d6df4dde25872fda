#pragma once

#include <concepts>
#include <string>
#include <vector>

namespace afsmc::sim {

//! The navigation stage between a plant's sensors and its autopilot (plant → sensors → estimator
//! → autopilot): at each sample t_k, from the measurement and the actuators' positions at t_k
//! (what their encoders read; the plant's Command type), the estimate the autopilot flies on, of
//! the measurement's type. Its state lives in it; `log` writes its columns (the estimate of the
//! last step and whatever else it estimates), after the autopilot's. `estimate` allocates
//! nothing.
template <class E, class P>
concept Estimator = requires(E& e, const E& ce, const typename P::Measurement& m,
                             const typename P::Command& actuators, double*& row,
                             std::vector<std::string>& names) {
  { e.estimate(m, actuators) }
  noexcept->std::same_as<typename P::Measurement>;
  ce.columns(names);
  { ce.log(row) }
  noexcept;
};

//! The estimator that is none: the autopilot flies on the measurement itself (no columns). The
//! loop's default; with it a run is what it was before the seam existed, byte for byte.
template <class P>
struct PassThroughEstimator {
  [[nodiscard]] typename P::Measurement estimate(
      const typename P::Measurement& m, const typename P::Command& /*actuators*/) noexcept {
    return m;
  }
  void columns(std::vector<std::string>& /*names*/) const {}
  void log(double*& /*row*/) const noexcept {}
};

}  // namespace afsmc::sim
