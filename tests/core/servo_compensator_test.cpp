// ServoCompensator: the command filter's response in closed form, the servo driven onto the
// filtered virtual control (a ramp followed without the servo's lag), the magnitude and rate
// limits and bad parameters named.
#include "afsmc/control/servo_compensator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using afsmc::ServoCompensator;
using afsmc::ServoCompensatorParameters;

TEST(ServoCompensator, CommandFilterIsCriticallyDampedInClosedForm) {
  const double w = 5.0, Ts = 0.01;
  ServoCompensator c({1.0, w, 1.0, 100.0}, Ts);
  (void)c.step(0.0, 0.0);  // starts at the servo's position, at rest; one period of δ* = 0
  for (int k = 1; k <= 200; ++k) {
    (void)c.step(1.0, 0.0);
    // The unit step held from the first period: x_f = 1 − (1 + ω·t)·e^(−ω·t), ẋ_f = ω²·t·e^(−ω·t).
    const double t = k * Ts;
    EXPECT_NEAR(c.filtered(), 1.0 - (1.0 + w * t) * std::exp(-w * t), 1e-12) << t;
    EXPECT_NEAR(c.filtered_rate(), w * w * t * std::exp(-w * t), 1e-11) << t;
  }
}

// The servo itself, T·δ̇ = δ_c − δ, exact with δ_c held over each period.
double servo(double delta, double command, double T, double Ts) {
  return delta + (1.0 - std::exp(-Ts / T)) * (command - delta);
}

TEST(ServoCompensator, TheServoFollowsARampWithoutItsLag) {
  const double T = 1.0, Ts = 0.01, rate = 0.02;  // δ* = 0.02 rad/s · t
  ServoCompensator c({T, 40.0, 1.0, 1.0}, Ts);
  double compensated = 0.0, plain = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double star = rate * k * Ts;
    compensated = servo(compensated, c.step(star, compensated), T, Ts);
    plain = servo(plain, star, T, Ts);
  }
  const double star = rate * 1000 * Ts;
  // Fed δ* directly, the servo lags a ramp by rate·T; through the compensator by the filter's
  // 2/ω_f·rate and a period's hold (≈ rate·(0.05 + 0.01) s).
  EXPECT_NEAR(star - plain, rate * T, 0.02 * rate * T);
  EXPECT_LT(std::abs(star - compensated), 0.1 * rate * T);
}

TEST(ServoCompensator, ConvergesToAConstantVirtualControl) {
  const double T = 0.5, Ts = 0.05;
  ServoCompensator c({T, 10.0, 2.0, 0.3}, Ts);
  double delta = 0.1;
  for (int k = 0; k < 400; ++k)
    delta = servo(delta, c.step(-0.2, delta), T, Ts);
  EXPECT_NEAR(delta, -0.2, 1e-9);
}

TEST(ServoCompensator, TheFilteredCommandStaysWithinTheLimit) {
  ServoCompensator c({1.0, 40.0, 1.0, 0.2}, 0.01);
  for (int k = 0; k < 100; ++k) {
    (void)c.step(5.0, 0.0);
    EXPECT_LE(c.filtered(), 0.2);
  }
  EXPECT_EQ(c.filtered(), 0.2);
  EXPECT_EQ(c.filtered_rate(), 0.0);
}

TEST(ServoCompensator, TheRateLimitBoundsTheFilteredRateAndStillReachesTheTarget) {
  const double R = 0.1, w = 40.0, Ts = 0.01;  // 0.1 rad/s; a step of 0.2 rad takes ≈ 2 s
  ServoCompensator c({1.0, w, 1.0, 1.0, R}, Ts);
  double previous = 0.0, peak = 0.0;
  bool relaxed = false;
  for (int k = 0; k < 400; ++k) {
    (void)c.step(0.2, 0.0);
    // Rate-saturated, ẋ_f relaxes to R at 2·ω_f from below: never beyond it.
    EXPECT_LE(c.filtered_rate(), R + 1e-12) << k;
    EXPECT_GE(c.filtered(), previous - 1e-12) << k;    // monotonic to the target…
    EXPECT_LE(c.filtered(), 0.2 * (1.0 + 1e-6)) << k;  // …which it does not pass
    peak = std::max(peak, c.filtered_rate());
    if (k == 50) relaxed = std::abs(c.filtered_rate() - R) < 1e-9;  // at 0.5 s: at R
    previous = c.filtered();
  }
  EXPECT_TRUE(relaxed);
  EXPECT_NEAR(peak, R, 1e-9);
  EXPECT_NEAR(c.filtered(), 0.2, 1e-6);  // there after 4 s
  // Unlimited, the same step's peak rate is ω_f·0.2/e ≈ 2.9 rad/s.
  ServoCompensator fast({1.0, w, 1.0, 1.0}, Ts);
  double fast_peak = 0.0;
  for (int k = 0; k < 100; ++k) {
    (void)fast.step(0.2, 0.0);
    fast_peak = std::max(fast_peak, fast.filtered_rate());
  }
  EXPECT_GT(fast_peak, 2.5);
}

TEST(ServoCompensator, RejectsBadParametersNamingThem) {
  const auto rejects = [](ServoCompensatorParameters p, const char* name) {
    try {
      const ServoCompensator c(p, 0.01);
      ADD_FAILURE() << name << " accepted";
    } catch (const afsmc::ParameterError& e) {
      EXPECT_EQ(e.parameter(), name);
    }
  };
  rejects({0.0, 40.0, 1.0, 0.2}, "time_constant");
  rejects({1.0, -1.0, 1.0, 0.2}, "filter_frequency");
  rejects({1.0, 40.0, std::nan(""), 0.2}, "tracking_gain");
  rejects({1.0, 40.0, 1.0, 0.0}, "limit");
  rejects({1.0, 40.0, 1.0, 0.2, -1.0}, "rate_limit");
  EXPECT_THROW(ServoCompensator({1.0, 40.0, 1.0, 0.2}, 0.0), afsmc::ParameterError);
}

}  // namespace
