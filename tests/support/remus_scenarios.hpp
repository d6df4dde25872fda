#pragma once

#include "afsmc/scenario.hpp"

namespace afsmc::test {

//! The paper's Section 5.2 conditions for a short run: 5° initial roll, fin coefficients ×2 in
//! the plant, a Gauss–Markov current toward 120° (mean 0.3 m/s, bounded to [0, 0.6] m/s).
[[nodiscard]] inline Scenario disturbed(double duration_s) {
  Scenario s;
  s.simulation.duration_s = duration_s;
  auto& r = s.config_of<afsmc::plants::remus100::Remus100Plant>();
  r.vehicle.phi0_deg = 5.0;
  r.vehicle.fin_coefficient_factor = 2.0;
  r.current.model = plants::remus100::CurrentModel::gauss_markov;
  r.current.speed = {0.05, 0.03, 0.3, 0.3, 0.0, 0.6};
  r.current.direction_deg = 120.0;
  return s;
}

}  // namespace afsmc::test
