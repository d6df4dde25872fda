// Straight-and-level trim (trim.hpp): zero derivative at the solution, the closed-form special
// cases, the canonical numbers (reported in docs/plant.md) and bounded iteration.
#include "plants/remus100/trim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "afsmc/math/angle.hpp"
#include "plant_test_support.hpp"
#include "plants/remus100/fin_actuator.hpp"
#include "plants/remus100/remus100.hpp"

namespace {

using afsmc::rad2deg;
using afsmc::plants::remus100::FinIndex;
using afsmc::plants::remus100::FinVector;
using afsmc::plants::remus100::Remus100;
using afsmc::plants::remus100::Remus100Coefficients;
using afsmc::plants::remus100::solve_trim;
using afsmc::plants::remus100::State;
using afsmc::plants::remus100::StateIndex;
using afsmc::plants::remus100::TrimOptions;
using afsmc::plants::remus100::TrimResult;

void expect_zero_derivative(const Remus100& plant, const TrimResult& trim) {
  ASSERT_TRUE(trim.converged) << "residual " << trim.residual;
  const State dx = plant.derivative(trim.state, trim.fins);
  EXPECT_LE(dx.head<6>().cwiseAbs().maxCoeff(), 1e-9) << dx.transpose();
  EXPECT_LE(std::abs(dx[StateIndex::z]), 1e-9);      // level: no depth change
  EXPECT_EQ(dx.tail<3>(), Eigen::Vector3d::Zero());  // p = q = r = 0: attitude constant
  EXPECT_EQ(trim.state.segment<3>(3), Eigen::Vector3d::Zero());
}

TEST(Trim, CanonicalVehicleNeedsALargeSternPlaneAngle) {
  const Remus100 plant;
  const TrimResult trim = solve_trim(plant);
  expect_zero_derivative(plant, trim);
  const double u = trim.state[StateIndex::u], w = trim.state[StateIndex::w];
  const double theta = trim.state[StateIndex::theta], phi = trim.state[StateIndex::phi];
  const double ds = trim.fins[FinIndex::stern], dr = trim.fins[FinIndex::rudder];
  std::printf(
      "canonical trim: u = %.4f m/s, v = %.5f m/s, w = %.5f m/s, phi = %.3f deg, theta = %.3f "
      "deg, delta_s = %.3f deg, delta_r = %.3f deg, alpha = %.3f deg (%d iterations, "
      "residual %.1e)\n",
      u, trim.state[StateIndex::v], w, rad2deg(phi), rad2deg(theta), rad2deg(ds), rad2deg(dr),
      rad2deg(std::atan2(w, u)), trim.iterations, trim.residual);
  // B − W = 7 N up must be cancelled by down-force: the hull flies nose down at a negative angle
  // of attack (Zuw·u·w > 0) and the stern planes are held at δs < 0 (Zuuds·u²·δs > 0), whose
  // nose-up moment balances the Munk moment Muw·u·w < 0.
  EXPECT_LT(theta, 0.0);
  EXPECT_LT(w, 0.0);
  EXPECT_LT(ds, 0.0);
  EXPECT_GT(std::abs(ds),
            0.5 * afsmc::plants::remus100::kPresteroFinLimit);          // over half the range …
  EXPECT_LT(std::abs(ds), afsmc::plants::remus100::kPresteroFinLimit);  // … but within it
  EXPECT_NEAR(theta, std::atan2(w, u), afsmc::deg2rad(0.1));  // flight path ≈ level (φ ≠ 0)
  EXPECT_LT(u, std::sqrt(3.86 / 1.62));                       // the angle of attack costs speed
  EXPECT_NEAR(rad2deg(phi), -5.3, 0.2);                       // the propeller torque's roll
}

TEST(Trim, WithoutNetBuoyancyAndPropellerTorqueIsPureSurge) {
  Remus100Coefficients c;
  c.B = c.W;
  c.Kprop = 0.0;
  const Remus100 plant(c);
  const TrimResult trim = solve_trim(plant);
  expect_zero_derivative(plant, trim);
  EXPECT_NEAR(trim.state[StateIndex::u], std::sqrt(c.Xprop / -c.Xuu), 1e-10);
  for (const Eigen::Index i : {StateIndex::v, StateIndex::w, StateIndex::phi, StateIndex::theta}) {
    EXPECT_NEAR(trim.state[i], 0.0, 1e-10) << i;
  }
  EXPECT_NEAR(trim.fins.cwiseAbs().maxCoeff(), 0.0, 1e-10);
}

TEST(Trim, PropellerTorqueRollMatchesTheStaticBalance) {
  Remus100Coefficients c;
  c.B = c.W;
  const Remus100 plant(c);
  const TrimResult trim = solve_trim(plant);
  expect_zero_derivative(plant, trim);
  const double phi = trim.state[StateIndex::phi];
  EXPECT_NEAR(phi, std::asin(c.Kprop / (c.zg * c.W)), afsmc::deg2rad(0.01));
  EXPECT_NEAR(phi, afsmc::deg2rad(plant_test::reference_value("phi0_trim")), afsmc::deg2rad(0.5));
}

// Fins enter only as factor·δ: doubling the fin coefficients halves the trim deflections and
// leaves the rest of the trim unchanged.
TEST(Trim, FinFactorScalesTheDeflections) {
  const TrimResult nominal = solve_trim(Remus100());
  const TrimResult doubled = solve_trim(Remus100({}, 2.0));
  ASSERT_TRUE(nominal.converged);
  ASSERT_TRUE(doubled.converged);
  EXPECT_LT((doubled.fins - 0.5 * nominal.fins).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((doubled.state - nominal.state).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Trim, IsIndependentOfHeading) {
  const Remus100 plant;
  TrimOptions options;
  options.heading = 2.0;
  const TrimResult turned = solve_trim(plant, options);
  const TrimResult north = solve_trim(plant);
  expect_zero_derivative(plant, turned);
  EXPECT_EQ(turned.state[StateIndex::psi], 2.0);
  EXPECT_LT((turned.fins - north.fins).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Trim, StopsAfterMaxIterations) {
  TrimOptions options;
  options.max_iterations = 1;
  const TrimResult trim = solve_trim(Remus100(), options);
  EXPECT_EQ(trim.iterations, 1);
  EXPECT_FALSE(trim.converged);
  EXPECT_GT(trim.residual, options.tolerance);
}

TEST(Trim, RejectsBadOptions) {
  TrimOptions options;
  options.max_iterations = 0;
  EXPECT_THROW((void)solve_trim(Remus100(), options), afsmc::ParameterError);
  options = {};
  options.tolerance = -1.0;
  EXPECT_THROW((void)solve_trim(Remus100(), options), afsmc::ParameterError);
}

}  // namespace
