// Example 1: one AFSMC channel on a plant it knows nothing about.
//
// The plant is the error dynamics ṡ = β·(u − u*(s, t)) with an unknown gain β > 0 and an unknown
// ideal control u*; the controller knows only the control direction d = sgn(β) = +1.
// Build: part of the default build (build/bin/example_01_afsmc_channel); CI runs it.
#include <cmath>
#include <cstdio>

#include "afsmc/control/afsmc_channel.hpp"

int run() {
  afsmc::AfsmcParameters p;
  p.partition = afsmc::GaussianPartition::evenly_spaced(6, 1.0);  // 6 rules over s ∈ [−1, 1]
  p.b0.resize(6);
  p.b0 << -0.5, -0.25, -0.05, 0.05, 0.25, 0.5;  // the paper's B̂(0), Section 5.1
  p.alpha1 = 10.0;                              // Eq. (54)
  p.alpha2 = 8.0;                               // Eq. (56)
  p.direction = 1.0;                            // d = sgn(∂ṡ/∂u)
  p.boundary_layer = 0.02;                      // a robust option (docs/design.md §3.3)
  p.validate();

  afsmc::AfsmcState x = afsmc::initial_state(p);
  const double Ts = 0.001, beta = 3.0;
  double s = 1.0;
  for (int k = 0; k <= 10000; ++k) {
    const double t = k * Ts;
    const afsmc::AfsmcOutput out = afsmc::step(p, x, s, Ts);
    const double u_star = 0.4 * std::tanh(3.0 * s) + 0.2 * std::sin(t);
    s += Ts * beta * (out.u - u_star);  // the plant, forward Euler
    if (k % 2000 == 0)
      std::printf("t = %4.1f s   s = %+.5f   u = %+.4f   kappa = %.4f\n", t, s, out.u, x.kappa_hat);
  }
  return std::abs(s) < 0.05 ? 0 : 1;  // the example fails loudly if the loop does not converge
}

int main() {
  try {
    return run();
  } catch (const afsmc::ParameterError& e) {
    std::fprintf(stderr, "bad parameter: %s\n", e.what());
    return 2;
  }
}
