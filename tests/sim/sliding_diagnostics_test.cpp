// sim::SlidingDiagnostics on sliding variables whose figures are known in closed form.
#include "afsmc/sim/sliding_diagnostics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "afsmc/parameter_error.hpp"

namespace {

using afsmc::sim::SlidingDiagnostics;
using afsmc::sim::SlidingSample;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// s = e^(−t): reaches |s| ≤ 0.05 at ln 20 = 2.996 s (the first sample after it: 3.00 s), stays
// in; κ̂ = 1 + 2t grows at 2 per second; every command is clipped before 1 s.
TEST(SlidingDiagnostics, ExponentialReaching) {
  constexpr double dt = 0.01, T = 10.0;
  SlidingDiagnostics d(0.05, T);
  for (int k = 0; k <= 1000; ++k) {
    const double t = k * dt;
    d.update(t, dt, SlidingSample{std::exp(-t), 1.0 + 2.0 * t, t < 1.0});
  }
  const auto r = d.result();
  EXPECT_NEAR(r.reaching_time, 3.0, 1e-12);
  EXPECT_GE(r.reaching_time, std::log(20.0));
  EXPECT_EQ(r.fraction_in_band, 1.0);
  EXPECT_NEAR(r.saturated_fraction, 100.0 / 1001.0, 1e-15);
  EXPECT_NEAR(r.kappa_final, 21.0, 1e-12);
  EXPECT_NEAR(r.kappa_growth_rate, 2.0, 1e-9);
  EXPECT_NEAR(r.v_final, 0.5 * std::exp(-20.0), 1e-20);
  EXPECT_NEAR(r.v_max_after_reaching, 0.5 * std::exp(-6.0), 1e-15);
  EXPECT_EQ(r.samples, 1001.0);
}

// s = 0.1·sin t: inside |s| ≤ 0.05 a third of the time (|sin t| ≤ ½), reached at once; V_s
// peaks at 0.005; a law without κ̂ reports none.
TEST(SlidingDiagnostics, OscillationAboutTheSurface) {
  constexpr double dt = 1e-3, T = 60.0 * std::numbers::pi;
  SlidingDiagnostics d(0.05, T);
  const auto n = static_cast<int>(T / dt);
  for (int k = 0; k < n; ++k)
    d.update(k * dt, dt, SlidingSample{0.1 * std::sin(k * dt), kNaN, false});
  const auto r = d.result();
  EXPECT_EQ(r.reaching_time, 0.0);
  EXPECT_NEAR(r.fraction_in_band, 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(r.v_max_after_reaching, 0.005, 1e-9);
  EXPECT_EQ(r.saturated_fraction, 0.0);
  EXPECT_TRUE(std::isnan(r.kappa_final));
  EXPECT_TRUE(std::isnan(r.kappa_growth_rate));
}

// Never within the band: no reaching time, no fraction in it.
TEST(SlidingDiagnostics, NeverReached) {
  SlidingDiagnostics d(0.05, 1.0);
  for (int k = 0; k < 100; ++k)
    d.update(k * 0.01, 0.01, SlidingSample{1.0 + k * 0.01, 0.0, true});
  const auto r = d.result();
  EXPECT_TRUE(std::isnan(r.reaching_time));
  EXPECT_TRUE(std::isnan(r.fraction_in_band));
  EXPECT_TRUE(std::isnan(r.v_max_after_reaching));
  EXPECT_EQ(r.saturated_fraction, 1.0);
  EXPECT_EQ(r.kappa_growth_rate, 0.0);
}

TEST(SlidingDiagnostics, RejectsANonPositiveBandOrDuration) {
  EXPECT_THROW(SlidingDiagnostics(0.0, 1.0), afsmc::ParameterError);
  EXPECT_THROW(SlidingDiagnostics(kNaN, 1.0), afsmc::ParameterError);
  EXPECT_THROW(SlidingDiagnostics(0.05, -1.0), afsmc::ParameterError);
  const auto r = SlidingDiagnostics(0.05, 1.0).result();
  EXPECT_EQ(r.samples, 0.0);
  EXPECT_TRUE(std::isnan(r.reaching_time));
}

}  // namespace
