#pragma once

#include <cstddef>
#include <vector>

namespace afsmc::sim {

//! A loop broken at one channel's actuator command, the way a loop is measured where it is
//! closed (the "broken-loop" frequency response of flight testing): at each sample t_k a known
//! signal d_k is added to the command u_c,k the autopilot computed, so that u_p,k = u_c,k + d_k
//! goes on to the delay and the actuator; the loop records both. Around an operating point the
//! loop answers u_c = −L·u_p, L the transfer of everything else in the loop (delay, ZOH,
//! actuator, plant, sensors, estimator, autopilot): L(jω) = −U_c(jω)/U_p(jω), and the
//! sensitivity S = 1/(1 + L) = U_p/D (measured by `afsmc margins`: src/study/margins.cpp).
struct LoopBreak {
  std::size_t channel = 0;       //!< the channel whose command is broken
  std::vector<double> injected;  //!< d_k for k = 0 … N (the run's N + 1 samples)
  std::vector<double> computed;  //!< u_c,k, filled by the loop
  std::vector<double> applied;   //!< u_p,k = u_c,k + d_k, filled by the loop
};

}  // namespace afsmc::sim
