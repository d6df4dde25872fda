// Fin actuators (fin_actuator.hpp): amplitude limit, rate limit, exact first-order lag,
// quantization and deadband.
#include "plants/remus100/fin_actuator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "afsmc/math/angle.hpp"
#include "afsmc/random.hpp"
#include "plant_test_support.hpp"

namespace {

using afsmc::plants::remus100::FinActuator;
using afsmc::plants::remus100::FinActuatorParameters;
using afsmc::plants::remus100::FinVector;

TEST(FinActuator, DefaultLimitIsTheCsvValue) {
  EXPECT_DOUBLE_EQ(afsmc::plants::remus100::kPresteroFinLimit,
                   afsmc::deg2rad(plant_test::reference_value("delta_max")));
  EXPECT_EQ(FinActuatorParameters{}.amplitude_limit, afsmc::plants::remus100::kPresteroFinLimit);
}

TEST(FinActuator, WithoutDynamicsTheActualIsTheClippedCommand) {
  FinActuator fins;
  const double limit = afsmc::plants::remus100::kPresteroFinLimit;
  EXPECT_EQ(fins.advance(FinVector(0.1, -0.05), 0.01), FinVector(0.1, -0.05));
  EXPECT_EQ(fins.advance(FinVector(1.0, -1.0), 0.01), FinVector(limit, -limit));
  EXPECT_EQ(fins.commanded(), FinVector(1.0, -1.0));  // the command stays observable
  EXPECT_EQ(fins.actual(), FinVector(limit, -limit));
}

TEST(FinActuator, AmplitudeAndRateLimitsAreNeverExceeded) {
  FinActuatorParameters p;
  p.amplitude_limit = afsmc::deg2rad(15.0);
  p.rate_limit = afsmc::deg2rad(30.0);
  p.time_constant = 0.05;
  FinActuator fins(p);
  afsmc::Xoshiro256ss rng(99);
  const double h = 0.01;
  bool hit_limit = false, hit_rate = false;
  for (int k = 0; k < 20000; ++k) {
    const FinVector before = fins.actual();
    // A slow sweep beyond the limit plus step-to-step noise that the rate limit must cut.
    const double sweep = 0.4 * std::sin(2.0 * std::numbers::pi * 0.1 * k * h);
    const FinVector command(sweep + 0.2 * (afsmc::uniform01(rng) - 0.5),
                            -sweep + 0.2 * (afsmc::uniform01(rng) - 0.5));
    const FinVector after = fins.advance(command, h);
    ASSERT_LE(after.cwiseAbs().maxCoeff(), p.amplitude_limit);
    ASSERT_LE((after - before).cwiseAbs().maxCoeff(), p.rate_limit * h * (1 + 1e-12));
    hit_limit |= after.cwiseAbs().maxCoeff() == p.amplitude_limit;
    hit_rate |= (after - before).cwiseAbs().maxCoeff() > 0.999 * p.rate_limit * h;
  }
  EXPECT_TRUE(hit_limit);  // the limits were active, not merely unreached
  EXPECT_TRUE(hit_rate);
}

TEST(FinActuator, RateLimitRampsAtTheRate) {
  FinActuatorParameters p;
  p.rate_limit = 0.5;  // rad/s
  FinActuator fins(p);
  for (int k = 0; k < 20; ++k)
    (void)fins.advance(FinVector(0.2, -0.2), 0.01);
  EXPECT_NEAR(fins.actual()[0], 0.1, 1e-12);  // 0.5 rad/s · 0.2 s
  EXPECT_NEAR(fins.actual()[1], -0.1, 1e-12);
  for (int k = 0; k < 100; ++k)
    (void)fins.advance(FinVector(0.2, -0.2), 0.01);
  EXPECT_EQ(fins.actual(), FinVector(0.2, -0.2));  // arrived, no overshoot
}

// The exact discretization gives the continuous step response at the sample times for any h.
TEST(FinActuator, LagConvergesWithItsTimeConstant) {
  for (const double h : {0.001, 0.01, 0.05}) {
    FinActuatorParameters p;
    p.time_constant = 0.2;
    FinActuator fins(p);
    const FinVector command(0.1, -0.05);
    const int steps = static_cast<int>(std::lround(p.time_constant / h));
    for (int k = 0; k < steps; ++k)
      (void)fins.advance(command, h);
    const double reached = 1.0 - std::exp(-1.0);  // 63.2 % after one τ
    EXPECT_NEAR(fins.actual()[0], reached * command[0], 1e-12) << "h = " << h;
    EXPECT_NEAR(fins.actual()[1], reached * command[1], 1e-12) << "h = " << h;
    for (int k = 0; k < 19 * steps; ++k)
      (void)fins.advance(command, h);
    EXPECT_NEAR(fins.actual()[0], (1.0 - std::exp(-20.0)) * command[0], 1e-12);  // after 20 τ
  }
}

TEST(FinActuator, ZeroStepOnlyRecordsTheCommand) {
  FinActuatorParameters p;
  p.time_constant = 0.1;
  FinActuator fins(p, FinVector(0.05, 0.0));
  EXPECT_EQ(fins.advance(FinVector(0.2, 0.2), 0.0), FinVector(0.05, 0.0));
  EXPECT_EQ(fins.commanded(), FinVector(0.2, 0.2));
  fins.reset(FinVector(1.0, -0.01));
  EXPECT_EQ(fins.actual(), FinVector(afsmc::plants::remus100::kPresteroFinLimit, -0.01));
}

TEST(FinActuator, QuantizationRoundsTheCommandToTheEncoderStep) {
  FinActuatorParameters p;
  p.quantization = afsmc::deg2rad(0.5);
  FinActuator fins(p);
  const double q = p.quantization;
  for (const double c : {0.0, 0.001, 0.2 * q, 0.49 * q, 0.51 * q, 1.3 * q, -2.74 * q, 0.1}) {
    fins.advance(FinVector(c, -c), 0.01);
    EXPECT_DOUBLE_EQ(fins.actual()[0], q * std::round(c / q)) << c;
    EXPECT_DOUBLE_EQ(fins.actual()[1], q * std::round(-c / q)) << c;
    EXPECT_LE(std::abs(fins.actual()[0] - c), 0.5 * q + 1e-15) << c;
  }
}

TEST(FinActuator, ADeadbandIsAPlayTheServoDoesNotCorrect) {
  // Width b: the fin follows the command only once it leaves [δ − b/2, δ + b/2], then trails it
  // by b/2; reversing, it stays put until the command has crossed the whole band.
  FinActuatorParameters p;
  p.deadband = afsmc::deg2rad(1.0);
  FinActuator fins(p);
  const double half = 0.5 * p.deadband;
  const auto at = [&](double c) { return fins.advance(FinVector(c, c), 0.01)[0]; };
  EXPECT_DOUBLE_EQ(at(0.9 * half), 0.0);         // inside the band: no motion
  EXPECT_DOUBLE_EQ(at(-0.9 * half), 0.0);        // still inside
  EXPECT_DOUBLE_EQ(at(3.0 * half), 2.0 * half);  // left it: trails by b/2
  EXPECT_DOUBLE_EQ(at(2.0 * half), 2.0 * half);  // reversing within the band: holds
  EXPECT_DOUBLE_EQ(at(1.0 * half), 2.0 * half);  // at the band's other edge: still holds
  EXPECT_DOUBLE_EQ(at(-1.0 * half), 0.0);        // crossed it: trails from the other side
  // With a lag, the lag acts on the setpoint the deadband leaves.
  p.time_constant = 0.2;
  FinActuator lagged(p);
  for (int k = 0; k < 400; ++k)
    lagged.advance(FinVector(0.1, 0.1), 0.01);
  EXPECT_NEAR(lagged.actual()[0], 0.1 - half, 1e-9);
}

TEST(FinActuator, RejectsBadParameters) {
  const auto rejects = [](FinActuatorParameters p, const char* name) {
    try {
      const FinActuator fins(p);
      ADD_FAILURE() << name << " accepted";
    } catch (const afsmc::ParameterError& e) {
      EXPECT_EQ(e.parameter(), name);
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  FinActuatorParameters p;
  p.amplitude_limit = 0.0;
  rejects(p, "amplitude_limit");
  p = {};
  p.amplitude_limit = nan;
  rejects(p, "amplitude_limit");
  p = {};
  p.rate_limit = -1.0;
  rejects(p, "rate_limit");
  p = {};
  p.rate_limit = nan;
  rejects(p, "rate_limit");
  p = {};
  p.time_constant = -0.1;
  rejects(p, "time_constant");
  p = {};
  p.time_constant = nan;
  rejects(p, "time_constant");
  p = {};
  p.rate_limit = std::numeric_limits<double>::infinity();  // = no rate limit: fine
  EXPECT_NO_THROW(FinActuator{p});
  EXPECT_THROW(FinActuator({}, FinVector(0.5, 0.0)), afsmc::ParameterError);  // beyond 13.6°
  for (const char* name : {"deadband", "quantization"})
    for (const double bad : {-0.01, nan, 1.0}) {  // 1 rad: beyond the 13.6° limit
      p = {};
      (std::string_view(name) == "deadband" ? p.deadband : p.quantization) = bad;
      rejects(p, name);
    }
}

}  // namespace
