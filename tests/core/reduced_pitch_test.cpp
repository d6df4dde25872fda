// Closed loop on the paper's reduced pitch model Eq. (71) with nominal REMUS numbers: the AFSMC
// depth channel (surface Eq. (80), law Eqs. (49), (54)–(56), B̂(0) and α as printed) brings the
// depth to 10 m through θ alone — the under-actuated path — with the fin within its limit.
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cmath>

#include "afsmc/control/afsmc_channel.hpp"
#include "afsmc/math/angle.hpp"
#include "plants/remus100/reduced_pitch_model.hpp"
#include "plants/remus100/surfaces.hpp"

namespace {

using afsmc::plants::remus100::ReducedPitchModel;

TEST(ReducedPitchModel, FinSignAndStructure) {
  const ReducedPitchModel model({}, 1.54);
  EXPECT_LT(model.g52(), 0.0);  // +δs: nose down (Prestero's signs)
  // ∂ṡ_p/∂δs = −g52 > 0: the control direction is d = +1 (docs/design.md §5).
  const auto x = model.derivative({3.0, 0.1, 0.0}, 0.0);
  EXPECT_DOUBLE_EQ(x[0], -1.54 * 0.1);  // ż = −u0·θ
  EXPECT_EQ(x[1], 0.0);                 // θ̇ = q
  EXPECT_LT(x[2], 0.0);                 // nose-up θ: the metacentric moment pitches it back
}

struct PitchRun {
  double z_final = 0, max_abs_fin = 0, max_abs_z_error_late = 0, min_theta = 0;
};

PitchRun fly(double fin_limit_deg, double duration) {
  namespace odeint = boost::numeric::odeint;
  const ReducedPitchModel model({}, 1.54);
  const double k1 = 0.15, k2 = 1.0, z_d = 10.0, Ts = 0.01;
  const afsmc::LinearSurface surface = afsmc::plants::remus100::pitch_surface(k1, k2, model.u0);
  afsmc::AfsmcParameters p;
  p.partition = afsmc::GaussianPartition::evenly_spaced(6, 1.0);
  p.b0.resize(6);
  p.b0 << -0.5, -0.25, -0.05, 0.05, 0.25, 0.5;
  p.alpha1 = 10.0;
  p.alpha2 = 8.0;
  p.direction = 1.0;
  p.u_max = afsmc::deg2rad(fin_limit_deg);
  p.validate();
  afsmc::AfsmcState state = afsmc::initial_state(p);

  ReducedPitchModel::State x{0.0, 0.0, 0.0};
  odeint::runge_kutta4<ReducedPitchModel::State, double, ReducedPitchModel::State, double,
                       odeint::vector_space_algebra>
      rk4;
  PitchRun run;
  const int steps = static_cast<int>(duration / Ts);
  for (int k = 0; k < steps; ++k) {
    const double s =
        surface(afsmc::plants::remus100::pitch_errors(z_d, x[0], 0.0, x[1], 0.0, x[2]));
    const double fin = afsmc::step(p, state, s, Ts).u;
    run.max_abs_fin = std::max(run.max_abs_fin, std::abs(fin));
    rk4.do_step([&](const ReducedPitchModel::State& y, ReducedPitchModel::State& dydt,
                    double) { dydt = model.derivative(y, fin); },
                x, k * Ts, Ts);
    run.min_theta = std::min(run.min_theta, x[1]);
    if (k * Ts > 0.75 * duration)
      run.max_abs_z_error_late = std::max(run.max_abs_z_error_late, std::abs(z_d - x[0]));
  }
  run.z_final = x[0];
  return run;
}

TEST(ReducedPitchClosedLoop, ReachesTenMetresThroughPitchAlone) {
  const PitchRun run = fly(13.6, 120.0);
  EXPECT_NEAR(run.z_final, 10.0, 0.5);
  EXPECT_LT(run.max_abs_z_error_late, 0.5);  // stays there over the last quarter
  EXPECT_LE(run.max_abs_fin, afsmc::deg2rad(13.6) + 1e-15);
  EXPECT_LT(run.min_theta, afsmc::deg2rad(-1.0));  // it dived nose down: depth came through θ
}

}  // namespace
