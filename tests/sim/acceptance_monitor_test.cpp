// The acceptance's judged window (sim::AcceptanceSpec): a tolerance must hold over the last hold_s
// of every steady stretch of the reference, or from settle_s after the stretch begins if that is
// earlier; hold_s = 0 with settle_s = inf is the old rule (at the last sample only). Rows are fed
// by hand: one channel y tracking r = 0, an actuator u, logged every 0.05 s for 200 s.
#include "afsmc/sim/acceptance_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using afsmc::TimeInterval;
using afsmc::sim::Acceptance;
using afsmc::sim::AcceptanceMonitor;
using afsmc::sim::AcceptanceSpec;
using afsmc::sim::ChannelSpec;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPeriod = 0.05;
constexpr int kRows = 4000;  // t = 0 … 200 s

// Flies y(t) (r = 0) through a monitor with tolerance 1 and the given window; `moving` are the
// reference's transitions.
Acceptance judge(const std::function<double(double)>& y, double settle_s, double hold_s,
                 const std::vector<TimeInterval>& moving = {}) {
  const ChannelSpec channel{"x", "y", "r", "u", "m", false, 1.0, "N"};
  AcceptanceSpec spec{{1.0}, settle_s, hold_s, {}};
  spec.end_s = kRows * kPeriod;
  AcceptanceMonitor monitor({channel}, {afsmc::sim::steady_stretches(moving)}, spec, {"y"});
  const std::vector<std::string> names{"t", "y", "r", "u"};
  monitor.header(names);
  for (int k = 0; k <= kRows; ++k) {
    const double t = k * kPeriod;
    const std::vector<double> row{t, y(t), 0.0, 0.5};
    monitor.row(row);
  }
  return monitor.result();
}

// Inside the tolerance (|y| = 0.5) from `from` on; 3 (outside) before.
std::function<double(double)> settles_at(double from) {
  return [from](double t) { return t < from ? 3.0 : 0.5; };
}

TEST(AcceptanceWindow, ALastSecondEntryFailsAFiftySecondHoldAndPassedTheOldRule) {
  const Acceptance strict = judge(settles_at(199.05), kInf, 50.0);
  EXPECT_FALSE(strict.passed());
  EXPECT_DOUBLE_EQ(strict.channels[0].held_from_s, 199.05);
  EXPECT_DOUBLE_EQ(strict.channels[0].judged_from_s, 150.0);
  EXPECT_DOUBLE_EQ(strict.channels[0].max_settled_error, 3.0);
  EXPECT_DOUBLE_EQ(strict.hold_s, 50.0);

  const Acceptance old_rule = judge(settles_at(199.05), kInf, 0.0);
  EXPECT_TRUE(old_rule.passed());  // what "held to the end" used to accept
  EXPECT_DOUBLE_EQ(old_rule.channels[0].judged_from_s, 200.0);
  EXPECT_DOUBLE_EQ(old_rule.channels[0].max_settled_error, 0.5);
}

TEST(AcceptanceWindow, HeldFromBeforeTheWindowPassesAndTheWindowEdgeIsInclusive) {
  const Acceptance early = judge(settles_at(140.0), kInf, 50.0);
  EXPECT_TRUE(early.passed());
  EXPECT_DOUBLE_EQ(early.channels[0].max_settled_error, 0.5);  // over [150, 200] only

  EXPECT_TRUE(judge(settles_at(150.0), kInf, 50.0).passed());
  EXPECT_FALSE(judge(settles_at(150.05), kInf, 50.0).passed());
}

TEST(AcceptanceWindow, ALimitCycleThatEndsInsideTheToleranceFails) {
  // ±4 with a 20 s period: inside the tolerance at the last sample, as servo-lag's heading was.
  const auto cycle = [](double t) {
    return 4.0 * std::cos(2.0 * std::numbers::pi * (t - 200.0) / 20.0 + 1.5);
  };
  ASSERT_LE(std::abs(cycle(200.0)), 1.0);
  EXPECT_TRUE(judge(cycle, kInf, 0.0).passed());
  const Acceptance a = judge(cycle, kInf, 50.0);
  EXPECT_FALSE(a.passed());
  EXPECT_NEAR(a.channels[0].max_settled_error, 4.0, 0.01);
}

TEST(AcceptanceWindow, AnEarlierSettleDeadlineIsTheStricterRule) {
  // settle_s = 100: judged from t = 100, before the final window's 150.
  EXPECT_FALSE(judge(settles_at(120.0), 100.0, 50.0).passed());
  EXPECT_TRUE(judge(settles_at(100.0), 100.0, 50.0).passed());
  EXPECT_DOUBLE_EQ(judge(settles_at(100.0), 100.0, 50.0).channels[0].judged_from_s, 100.0);
  // A later deadline does not loosen the final window.
  EXPECT_FALSE(judge(settles_at(160.0), 180.0, 50.0).passed());
}

TEST(AcceptanceWindow, EveryStretchIsJudgedOverItsOwnFinalWindow) {
  // The reference moves over [100, 110): stretches [0, 100) and [110, 200].
  const std::vector<TimeInterval> moving{{100.0, 110.0}};
  // Outside over [40, 60): it overlaps the first stretch's window [50, 100), the run fails;
  // outside over [30, 45) only, before that window, it passes.
  const auto bump = [](double from, double to) {
    return [from, to](double t) { return t >= from && t < to ? 3.0 : 0.5; };
  };
  EXPECT_FALSE(judge(bump(40.0, 60.0), kInf, 50.0, moving).passed());
  EXPECT_TRUE(judge(bump(30.0, 45.0), kInf, 50.0, moving).passed());
  // Outside while the reference moves: not judged.
  EXPECT_TRUE(judge(bump(100.0, 110.0), kInf, 50.0, moving).passed());
  // Outside at the second stretch's window start.
  const Acceptance late = judge(bump(150.0, 150.2), kInf, 50.0, moving);
  EXPECT_FALSE(late.passed());
  EXPECT_DOUBLE_EQ(late.channels[0].judged_from_s, 150.0);
}

TEST(AcceptanceWindow, AStretchShorterThanTheWindowIsJudgedWhole) {
  // The reference moves over [20, 30): the first stretch, [0, 20), is shorter than 50 s.
  const std::vector<TimeInterval> moving{{20.0, 30.0}};
  const auto start_transient = [](double t) { return t < 5.0 ? 3.0 : 0.5; };
  EXPECT_FALSE(judge(start_transient, kInf, 50.0, moving).passed());
  EXPECT_TRUE(judge(start_transient, kInf, 0.0, moving).passed());  // judged at its end only
  EXPECT_TRUE(judge(start_transient, 5.0, 0.0, moving).passed());   // from 5 s on
}

TEST(AcceptanceWindow, ANegativeOrInfiniteHoldIsRefused) {
  EXPECT_THROW(judge(settles_at(0.0), kInf, -1.0), std::invalid_argument);
  EXPECT_THROW(judge(settles_at(0.0), kInf, kInf), std::invalid_argument);
  EXPECT_THROW(judge(settles_at(0.0), kInf, std::nan("")), std::invalid_argument);
}

}  // namespace
