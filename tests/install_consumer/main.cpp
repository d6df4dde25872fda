// Uses the installed core the way a vehicle computer would: one AFSMC channel step.
#include <afsmc/control/afsmc_channel.hpp>
#include <cmath>
#include <plants/remus100/surfaces.hpp>

int main() {
  afsmc::AfsmcParameters p;
  p.partition = afsmc::GaussianPartition::evenly_spaced(6, 1.0);
  p.b0 = afsmc::RuleVector::LinSpaced(6, -0.5, 0.5);
  p.u_max = afsmc::deg2rad(13.6);
  p.validate();
  afsmc::AfsmcState state = afsmc::initial_state(p);
  const double s = afsmc::plants::remus100::pitch_surface(
      0.15, 1.0, 1.54)(afsmc::plants::remus100::pitch_errors(10.0, 0.0, 0.0, 0.0, 0.0, 0.0));
  const double u = afsmc::step(p, state, s, 0.01).u;
  return std::isfinite(u) && std::abs(u) <= p.u_max ? 0 : 1;
}
