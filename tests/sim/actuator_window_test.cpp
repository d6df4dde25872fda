// The actuator's last control periods, kept for the zoom of the actuator figures.
#include "afsmc/sim/actuator_window.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using afsmc::sim::ActuatorWindow;
using afsmc::sim::ActuatorWindowResult;

constexpr std::size_t kCapacity = ActuatorWindowResult::capacity;

TEST(ActuatorWindow, KeepsEverySampleOfARunShorterThanTheWindowInOrder) {
  ActuatorWindow w;
  EXPECT_EQ(w.result().size(), 0U);
  for (int k = 0; k < 7; ++k)
    w.update(0.01 * k, k, -k);
  const ActuatorWindowResult r = w.result();
  ASSERT_EQ(r.size(), 7U);
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_DOUBLE_EQ(r.t[i], 0.01 * static_cast<double>(i));
    EXPECT_DOUBLE_EQ(r.actual[i], static_cast<double>(i));
    EXPECT_DOUBLE_EQ(r.command[i], -static_cast<double>(i));
  }
  EXPECT_DOUBLE_EQ(r.variation(), 6.0);
}

TEST(ActuatorWindow, KeepsTheLastPeriodsOfALongRunOldestFirst) {
  ActuatorWindow w;
  const int n = 1000 + 37;  // wraps the ring several times, not at its start
  for (int k = 0; k < n; ++k)
    w.update(0.05 * k, std::sin(0.1 * k), std::cos(0.1 * k));
  const ActuatorWindowResult r = w.result();
  ASSERT_EQ(r.size(), kCapacity);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const int k = n - static_cast<int>(kCapacity) + static_cast<int>(i);
    EXPECT_DOUBLE_EQ(r.t[i], 0.05 * k) << i;
    EXPECT_DOUBLE_EQ(r.actual[i], std::sin(0.1 * k)) << i;
    EXPECT_DOUBLE_EQ(r.command[i], std::cos(0.1 * k)) << i;
  }
}

TEST(ActuatorWindow, AnActuatorAtEachSampleWhereThePreviousCommandPutItFollowsIt) {
  // An ideal actuator without delay: at t_k it is where the command of t_{k−1} put it.
  ActuatorWindow ideal, delayed;
  double previous = 0.0, before = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double command = (k % 3 == 0) ? 0.2 : -0.2;
    ideal.update(0.01 * k, previous, command);
    delayed.update(0.01 * k, before, command);  // one period of delay more
    before = previous;
    previous = command;
  }
  EXPECT_TRUE(ideal.result().follows_command());
  EXPECT_FALSE(delayed.result().follows_command());
  ActuatorWindow one;
  one.update(0.0, 0.0, 0.0);
  EXPECT_FALSE(one.result().follows_command());  // nothing to follow in one sample
}

TEST(ActuatorWindow, ANonFiniteSampleEndsTheRecord) {
  ActuatorWindow w;
  for (int k = 0; k < 5; ++k)
    w.update(k, k, k);
  w.update(5, std::numeric_limits<double>::quiet_NaN(), 0.0);
  w.update(6, 6, 6);  // after the non-finite sample: not recorded
  const ActuatorWindowResult r = w.result();
  ASSERT_EQ(r.size(), 5U);
  EXPECT_DOUBLE_EQ(r.t[4], 4.0);
  for (std::size_t i = 0; i < r.size(); ++i)
    EXPECT_TRUE(std::isfinite(r.actual[i]) && std::isfinite(r.command[i]));
}

}  // namespace
