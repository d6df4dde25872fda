// Time-signal references: closed-form values of each kind, the rate- and acceleration-limited
// schedule checked as a C¹ trajectory over 2000 random schedules, transition_duration as the
// minimum time, transitions(), validate(), initial_value/final_value.
#include "afsmc/reference/reference_signal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using afsmc::ConstantReference;
using afsmc::ProfileReference;
using afsmc::RampReference;
using afsmc::ReferenceSample;
using afsmc::ReferenceSignal;
using afsmc::sample;
using afsmc::ScheduleReference;
using afsmc::SetPoint;
using afsmc::StepReference;
using afsmc::TimeInterval;
using afsmc::transition_duration;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void expect_sample(const ReferenceSignal& r, double t, double value, double rate,
                   double acceleration) {
  const ReferenceSample x = sample(r, t);
  EXPECT_DOUBLE_EQ(x.value, value) << "t = " << t;
  EXPECT_DOUBLE_EQ(x.rate, rate) << "t = " << t;
  EXPECT_DOUBLE_EQ(x.acceleration, acceleration) << "t = " << t;
}

std::string parameter_of(const ReferenceSignal& r) {
  try {
    afsmc::validate(r);
  } catch (const afsmc::ParameterError& e) {
    return e.parameter();
  }
  return "(accepted)";
}

std::string message_of(const ReferenceSignal& r) {
  try {
    afsmc::validate(r);
  } catch (const afsmc::ParameterError& e) {
    return e.what();
  }
  return "(accepted)";
}

void expect_intervals(const ReferenceSignal& r, const std::vector<TimeInterval>& expected) {
  const std::vector<TimeInterval> got = afsmc::transitions(r);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_DOUBLE_EQ(got[i].begin, expected[i].begin) << "interval " << i;
    EXPECT_DOUBLE_EQ(got[i].end, expected[i].end) << "interval " << i;
  }
}

TEST(ReferenceSignal, ConstantStepAndRampInClosedForm) {
  expect_sample(ConstantReference{2.5}, -1e9, 2.5, 0, 0);
  expect_sample(ConstantReference{2.5}, 3.0, 2.5, 0, 0);

  const StepReference step{1.0, 4.0, 2.0};
  expect_sample(step, 1.999, 1.0, 0, 0);
  expect_sample(step, 2.0, 4.0, 0, 0);  // final from t = time on
  expect_sample(step, 50.0, 4.0, 0, 0);

  const RampReference ramp{1.0, 0.5, 2.0, 3.0};  // 1 → 3 at 0.5/s from t = 2: ends at t = 6
  expect_sample(ramp, 1.0, 1.0, 0, 0);
  expect_sample(ramp, 2.0, 1.0, 0.5, 0);  // the rate is right-continuous
  expect_sample(ramp, 4.0, 2.0, 0.5, 0);
  expect_sample(ramp, 6.0, 3.0, 0, 0);
  expect_sample(ramp, 9.0, 3.0, 0, 0);
  const RampReference down{0.0, -2.0, 1.0, -kInf};  // endless, downwards
  expect_sample(down, 0.0, 0.0, 0, 0);
  expect_sample(down, 101.0, -200.0, -2.0, 0);
  expect_sample(RampReference{1.0, 0.0, 0.0}, 10.0, 1.0, 0, 0);  // rate 0: constant
}

TEST(ReferenceSignal, ScheduleTrapezoidTriangleRampAndStep) {
  // 0 → 10 from t = 10 with v = 2, a = 0.5: v²/a = 8 <= 10, t_acc = 4, t_cruise = 1, total 9.
  const ScheduleReference trapezoid{0.0, {{10.0, 10.0}}, 2.0, 0.5};
  expect_sample(trapezoid, 9.999, 0.0, 0, 0);
  expect_sample(trapezoid, 10.0, 0.0, 0, 0.5);
  expect_sample(trapezoid, 12.0, 1.0, 1.0, 0.5);   // ½·0.5·2²
  expect_sample(trapezoid, 14.5, 5.0, 2.0, 0.0);   // 4 + 2·0.5, cruising
  expect_sample(trapezoid, 17.0, 9.0, 1.0, -0.5);  // 10 − ½·0.5·2²
  expect_sample(trapezoid, 19.0, 10.0, 0, 0);
  expect_sample(trapezoid, 100.0, 10.0, 0, 0);

  // Then back down by 2 from t = 30: triangular (2 < 8), t_acc = √(2/0.5) = 2, peak rate 1.
  const ScheduleReference two{0.0, {{10.0, 10.0}, {30.0, 8.0}}, 2.0, 0.5};
  expect_sample(two, 29.0, 10.0, 0, 0);
  expect_sample(two, 31.0, 9.75, -0.5, -0.5);
  expect_sample(two, 32.0, 9.0, -1.0, 0.5);  // the apex: decelerating from here
  expect_sample(two, 33.0, 8.25, -0.5, 0.5);
  expect_sample(two, 34.0, 8.0, 0, 0);

  // max_accel = inf: a ramp at max_rate (4 s for 8); both inf: a step at the point's time.
  const ScheduleReference ramp{1.0, {{0.0, 9.0}}, 2.0, kInf};
  expect_sample(ramp, -0.1, 1.0, 0, 0);
  expect_sample(ramp, 0.0, 1.0, 2.0, 0);
  expect_sample(ramp, 3.0, 7.0, 2.0, 0);
  expect_sample(ramp, 4.0, 9.0, 0, 0);
  const ScheduleReference steps{1.0, {{0.0, 9.0}, {1.0, -3.0}}};
  expect_sample(steps, -0.1, 1.0, 0, 0);
  expect_sample(steps, 0.0, 9.0, 0, 0);
  expect_sample(steps, 0.999, 9.0, 0, 0);
  expect_sample(steps, 1.0, -3.0, 0, 0);
  // max_rate = inf, finite accel: always triangular, 2√(D/a).
  const ScheduleReference bang{0.0, {{0.0, 8.0}}, kInf, 2.0};
  expect_sample(bang, 2.0, 4.0, 4.0, -2.0);
  expect_sample(bang, 3.0, 7.0, 2.0, -2.0);
  expect_sample(bang, 4.0, 8.0, 0, 0);
  // No points: constant at initial.
  expect_sample(ScheduleReference{3.0, {}}, 0.0, 3.0, 0, 0);
}

TEST(ReferenceSignal, ProfileIsPiecewiseLinearWithRightContinuousRate) {
  const ProfileReference p{{{0.0, 0.0}, {2.0, 4.0}, {3.0, 4.0}, {5.0, 0.0}}};
  expect_sample(p, -1.0, 0.0, 0, 0);
  expect_sample(p, 0.0, 0.0, 2.0, 0);  // at a knot: the slope of the segment that starts there
  expect_sample(p, 1.0, 2.0, 2.0, 0);
  expect_sample(p, 2.0, 4.0, 0.0, 0);
  EXPECT_DOUBLE_EQ(sample(p, 2.0 - 1e-9).rate, 2.0);  // left limit: the previous segment
  expect_sample(p, 2.5, 4.0, 0.0, 0);
  expect_sample(p, 3.0, 4.0, -2.0, 0);
  expect_sample(p, 4.0, 2.0, -2.0, 0);
  expect_sample(p, 5.0, 0.0, 0.0, 0);  // the last knot: at rest
  EXPECT_DOUBLE_EQ(sample(p, 5.0 - 1e-9).rate, -2.0);
  expect_sample(p, 7.0, 0.0, 0.0, 0);
  expect_sample(ProfileReference{{{1.0, 3.0}}}, 0.0, 3.0, 0, 0);
  expect_sample(ProfileReference{{{1.0, 3.0}}}, 2.0, 3.0, 0, 0);
}

TEST(ReferenceTransitionDuration, MatchesTheFormula) {
  EXPECT_DOUBLE_EQ(transition_duration(10.0, 2.0, 0.5), 2 * 4.0 + 1.0);  // trapezoid
  EXPECT_DOUBLE_EQ(transition_duration(-10.0, 2.0, 0.5), 9.0);           // sign-free
  EXPECT_DOUBLE_EQ(transition_duration(8.0, 2.0, 0.5), 8.0);  // D = v²/a: just reaches v
  EXPECT_DOUBLE_EQ(transition_duration(2.0, 2.0, 0.5), 2 * std::sqrt(2.0 / 0.5));  // triangle
  EXPECT_DOUBLE_EQ(transition_duration(8.0, 2.0, kInf), 4.0);                      // D/v
  EXPECT_DOUBLE_EQ(transition_duration(8.0, kInf, 2.0), 4.0);                      // 2√(D/a)
  EXPECT_EQ(transition_duration(8.0, kInf, kInf), 0.0);
  EXPECT_EQ(transition_duration(0.0, 2.0, 0.5), 0.0);
  EXPECT_EQ(transition_duration(0.0, 2.0, kInf), 0.0);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> log10_u(-2.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    const double D = std::pow(10.0, log10_u(rng) + 1.0);
    const double v = std::pow(10.0, log10_u(rng));
    const double a = std::pow(10.0, log10_u(rng));
    const double T = transition_duration(D, v, a);
    const double expected = D >= v * v / a ? 2 * v / a + (D - v * v / a) / v : 2 * std::sqrt(D / a);
    EXPECT_NEAR(T, expected, 1e-12 * expected);
    // Minimum time: in time τ, from rest to rest with these limits, the reachable distance is
    // v·(τ − v/a) if τ >= 2v/a (cruising) and a·τ²/4 otherwise. T reaches D; 1e-9 less does not.
    const auto reachable = [&](double tau) {
      return tau >= 2 * v / a ? v * (tau - v / a) : a * tau * tau / 4;
    };
    EXPECT_NEAR(reachable(T), D, 1e-12 * D);
    EXPECT_LT(reachable(T * (1 - 1e-9)), D);
    // And the transition of that duration keeps the limits and ends exactly on the target.
    const ScheduleReference r{0.0, {{0.0, D}}, v, a};
    for (int k = 0; k <= 100; ++k) {
      const ReferenceSample x = sample(r, T * k / 100.0);
      EXPECT_LE(std::abs(x.rate), v * (1 + 1e-12));
      EXPECT_LE(std::abs(x.acceleration), a * (1 + 1e-12));
      EXPECT_LE(x.value, D);
    }
    EXPECT_EQ(sample(r, T).value, D);
  }
}

// The instants at which a schedule transition switches phase: start, end of acceleration, start
// of deceleration, end.
std::vector<double> phase_switches(double t0, double delta, double v, double a) {
  const double D = std::abs(delta);
  const double T = transition_duration(delta, v, a);
  const double t_acc = std::isinf(a) ? 0.0 : std::min(v / a, std::sqrt(D / a));
  return {t0, t0 + t_acc, t0 + T - t_acc, t0 + T};
}

TEST(ReferenceSchedule, RandomSchedulesAreLimitedC1AndExact) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u(rng)); };
  int transitions_checked = 0;
  for (int n = 0; n < 2000; ++n) {
    ScheduleReference r;
    r.initial = -50 + 100 * u(rng);
    r.max_rate = u(rng) < 0.15 ? kInf : log_uniform(0.05, 5.0);
    r.max_accel = u(rng) < 0.15 ? kInf : log_uniform(0.01, 5.0);
    const int points = 1 + static_cast<int>(u(rng) * 5) % 5;
    double t = -10 + 20 * u(rng), from = r.initial;
    for (int i = 0; i < points; ++i) {
      const double to = u(rng) < 0.1 ? from : from - 20 + 40 * u(rng);
      r.points.push_back({t, to});
      const double T = transition_duration(to - from, r.max_rate, r.max_accel);
      // The next point as soon as this transition ends (touching) in a quarter of the cases.
      t = t + T + (u(rng) < 0.25 && T > 0 ? 0.0 : 0.1 + 5 * u(rng));
      from = to;
    }
    ASSERT_NO_THROW(afsmc::validate(ReferenceSignal{r}));
    const double v = r.max_rate, a = r.max_accel;

    // Every phase switch of the schedule (finite differences avoid them).
    std::vector<double> switches;
    from = r.initial;
    for (const SetPoint& p : r.points) {
      for (double s : phase_switches(p.time, p.value - from, v, a))
        switches.push_back(s);
      from = p.value;
    }
    const auto near_switch = [&](double time, double h) {
      return std::any_of(switches.begin(), switches.end(),
                         [&](double s) { return std::abs(time - s) <= 2 * h; });
    };

    EXPECT_EQ(sample(r, r.points.front().time - 1e-6).value, r.initial);
    from = r.initial;
    for (std::size_t i = 0; i < r.points.size(); ++i) {
      const SetPoint& p = r.points[i];
      const double T = transition_duration(p.value - from, v, a);
      const double t_end = p.time + T;
      const double s = p.value >= from ? 1 : -1;
      const double D = std::abs(p.value - from);
      const double peak = std::isinf(a) ? v : std::min(v, std::sqrt(D * a));
      SCOPED_TRACE("schedule " + std::to_string(n) + ", point " + std::to_string(i));
      ++transitions_checked;

      if (std::isfinite(v)) {
        EXPECT_EQ(sample(r, p.time).value, from);  // C⁰ start
      }
      EXPECT_EQ(sample(r, t_end).value, p.value);  // exactly the target
      const bool touching = i + 1 < r.points.size() && r.points[i + 1].time == t_end;
      ReferenceSample at_rest = sample(r, t_end);
      if (!touching) {  // (else t_end starts the next transition)
        EXPECT_EQ(at_rest.rate, 0.0);
        EXPECT_EQ(at_rest.acceleration, 0.0);
      }
      if (i + 1 < r.points.size() && r.points[i + 1].time > t_end) {
        at_rest = sample(r, 0.5 * (t_end + r.points[i + 1].time));  // held between transitions
        EXPECT_EQ(at_rest.value, p.value);
        EXPECT_EQ(at_rest.rate, 0.0);
      }

      // Dense samples over the transition and its switch instants (±1e-9 s), in time order.
      std::vector<double> times;
      for (int k = 0; k <= 100; ++k)
        times.push_back(p.time + T * k / 100.0);
      for (double sw : phase_switches(p.time, p.value - from, v, a)) {
        for (double dt : {-1e-9, 0.0, 1e-9}) {
          if (sw + dt >= p.time && sw + dt <= t_end) times.push_back(sw + dt);
        }
      }
      std::sort(times.begin(), times.end());
      double previous = sample(r, p.time).value;
      for (double time : times) {
        const ReferenceSample x = sample(r, time);
        EXPECT_LE(std::abs(x.rate), v * (1 + 1e-12));
        EXPECT_LE(std::abs(x.acceleration), a * (1 + 1e-12));
        EXPECT_GE(s * (x.value - previous), 0.0) << "not monotone at t = " << time;
        previous = x.value;

        // Central differences, h = 1e-6·(1 + |t|) s. Within a phase the value is a quadratic
        // and the rate linear in t, for which the central difference is exact; what remains is
        // rounding: the values (|r| <= ~300, ulp ~6e-14) and the instants (ulp(t)·peak rate)
        // carry ~1e-13, i.e. ~1e-7 after /2h. A tolerance of 1e-6·max(1, peak rate) (rate) and
        // 1e-6·max(1, a) (acceleration) keeps a 10x margin, while a wrong phase formula is off
        // by the order of the peak rate (>= 0.05 here) or of a (>= 0.01).
        const double h = 1e-6 * (1 + std::abs(time));
        if (near_switch(time, h)) continue;
        const ReferenceSample plus = sample(r, time + h), minus = sample(r, time - h);
        const double dt = (time + h) - (time - h);
        EXPECT_NEAR((plus.value - minus.value) / dt, x.rate, 1e-6 * std::max(1.0, peak))
            << "t = " << time;
        if (std::isfinite(a)) {
          EXPECT_NEAR((plus.rate - minus.rate) / dt, x.acceleration, 1e-6 * std::max(1.0, a))
              << "t = " << time;
        } else {
          EXPECT_EQ(plus.rate, minus.rate);
        }
      }

      // Continuity across every phase switch: the left and right limits at ±ε differ by at
      // most the largest slope times 2ε (plus rounding of the values, ~1e-13).
      const double eps = 1e-9;
      for (double sw : phase_switches(p.time, p.value - from, v, a)) {
        const ReferenceSample left = sample(r, sw - eps), right = sample(r, sw + eps);
        if (std::isfinite(v)) {
          EXPECT_NEAR(right.value, left.value, peak * 2 * eps * (1 + 1e-6) + 1e-12)
              << "value jumps at t = " << sw;
        }
        if (std::isfinite(a)) {
          EXPECT_NEAR(right.rate, left.rate, a * 2 * eps * (1 + 1e-6) + 1e-12)
              << "rate jumps at t = " << sw;
        }
      }
      from = p.value;
    }
  }
  EXPECT_GT(transitions_checked, 5000);
}

TEST(ReferenceTransitions, EachKind) {
  expect_intervals(ConstantReference{1.0}, {});
  expect_intervals(StepReference{0.0, 1.0, 3.0}, {{3.0, 3.0}});
  expect_intervals(StepReference{1.0, 1.0, 3.0}, {});
  expect_intervals(RampReference{1.0, 0.5, 2.0, 3.0}, {{2.0, 6.0}});
  expect_intervals(RampReference{1.0, -0.5, 2.0, -3.0}, {{2.0, 10.0}});
  expect_intervals(RampReference{1.0, 0.5, 2.0}, {{2.0, kInf}});
  expect_intervals(RampReference{1.0, -0.5, 2.0, -kInf}, {{2.0, kInf}});
  expect_intervals(RampReference{1.0, 0.0, 2.0}, {});
  expect_intervals(RampReference{1.0, 0.5, 2.0, 1.0}, {});

  // Schedule: 0 → 10 over [10, 19]; 10 → 10 gives nothing; 10 → 8 over [30, 34], touching 8 → 0
  // from 34 (triangular, 2√(8/0.5) = 8 s): merged into [30, 42]. Steps give [t, t].
  expect_intervals(
      ScheduleReference{0.0, {{10.0, 10.0}, {20.0, 10.0}, {30.0, 8.0}, {34.0, 0.0}}, 2.0, 0.5},
      {{10.0, 19.0}, {30.0, 42.0}});
  expect_intervals(ScheduleReference{0.0, {{1.0, 5.0}, {2.0, 5.0}, {3.0, 0.0}}},
                   {{1.0, 1.0}, {3.0, 3.0}});
  expect_intervals(ScheduleReference{2.0, {}}, {});

  // Profile: two adjacent sloped segments merge, a flat one separates them from the next.
  expect_intervals(
      ProfileReference{{{0.0, 0.0}, {1.0, 1.0}, {2.0, 3.0}, {3.0, 3.0}, {4.0, 1.0}, {5.0, 1.0}}},
      {{0.0, 2.0}, {3.0, 4.0}});
  expect_intervals(ProfileReference{{{0.0, 1.0}, {1.0, 1.0}}}, {});
  expect_intervals(ProfileReference{{{0.0, 1.0}}}, {});
}

TEST(ReferenceValidate, NamesTheOffendingMember) {
  // Accepted.
  for (const ReferenceSignal& ok : std::vector<ReferenceSignal>{
           ConstantReference{}, StepReference{0, 1, 2}, RampReference{}, RampReference{0, 1, 0},
           RampReference{0, -1, 0, -kInf}, RampReference{0, -1, 0, -2}, RampReference{0, 0, 0, -5},
           ScheduleReference{}, ScheduleReference{0, {{0, 10}, {9, 0}}, 2, 0.5},
           ScheduleReference{0, {{0, 10}, {0.5, 0}}}, ProfileReference{{{0, 1}}},
           ProfileReference{{{0, 1}, {1, 2}}}}) {
    EXPECT_EQ(parameter_of(ok), "(accepted)");
  }

  EXPECT_EQ(parameter_of(ConstantReference{kNaN}), "value");
  EXPECT_EQ(parameter_of(ConstantReference{kInf}), "value");
  EXPECT_EQ(parameter_of(StepReference{0, kNaN, 0}), "final");
  EXPECT_EQ(parameter_of(StepReference{0, 1, kInf}), "time");
  EXPECT_EQ(parameter_of(RampReference{kNaN, 1, 0}), "initial");
  EXPECT_EQ(parameter_of(RampReference{0, kInf, 0}), "rate");
  EXPECT_EQ(parameter_of(RampReference{0, 1, kNaN}), "start");
  EXPECT_EQ(parameter_of(RampReference{0, 1, 0, kNaN}), "final");
  EXPECT_EQ(parameter_of(RampReference{0, 1, 0, -1}), "final");  // wrong side
  EXPECT_EQ(parameter_of(RampReference{0, -1, 0, kInf}), "final");
  EXPECT_EQ(parameter_of(RampReference{0, -1, 0, 1}), "final");

  EXPECT_EQ(parameter_of(ScheduleReference{kNaN, {}}), "initial");
  EXPECT_EQ(parameter_of(ScheduleReference{0, {}, 0.0}), "max_rate");
  EXPECT_EQ(parameter_of(ScheduleReference{0, {}, -1.0}), "max_rate");
  EXPECT_EQ(parameter_of(ScheduleReference{0, {}, kNaN}), "max_rate");
  EXPECT_EQ(parameter_of(ScheduleReference{0, {}, 1.0, 0.0}), "max_accel");
  EXPECT_EQ(parameter_of(ScheduleReference{0, {}, 1.0, kNaN}), "max_accel");
  EXPECT_EQ(parameter_of(ScheduleReference{0, {{0, 1}, {1, kNaN}}}), "points[1].value");
  EXPECT_EQ(parameter_of(ScheduleReference{0, {{kNaN, 1}}}), "points[0].time");
  EXPECT_EQ(parameter_of(ScheduleReference{0, {{0, 1}, {2, 2}, {2, 3}}}), "points[2].time");
  EXPECT_EQ(parameter_of(ScheduleReference{0, {{0, 1}, {2, 2}, {1, 3}}}), "points[2].time");
  // 0 → 10 with v = 2, a = 0.5 lasts 9 s: a next point at t = 8 overlaps it by 1 s.
  const ScheduleReference overlapping{0, {{0, 10}, {8, 0}}, 2, 0.5};
  EXPECT_EQ(parameter_of(overlapping), "points[1].time");
  const std::string message = message_of(overlapping);
  EXPECT_NE(message.find("by 1 s"), std::string::npos) << message;
  EXPECT_NE(message.find("max_rate"), std::string::npos) << message;
  EXPECT_NE(message.find("space the points"), std::string::npos) << message;
  EXPECT_EQ(parameter_of(ScheduleReference{0, {{0, 10}, {9, 0}, {16, 1}}, 2, 0.5}),
            "points[2].time");  // 10 → 0 from t = 9 ends at 18

  EXPECT_EQ(parameter_of(ProfileReference{}), "points");
  EXPECT_EQ(parameter_of(ProfileReference{{{0, 1}, {1, kInf}}}), "points[1].value");
  EXPECT_EQ(parameter_of(ProfileReference{{{0, 1}, {1, 2}, {1, 3}}}), "points[2].time");
}

TEST(ReferenceValues, InitialAndFinal) {
  const auto expect_ends = [](const ReferenceSignal& r, double initial, double final) {
    EXPECT_EQ(afsmc::initial_value(r), initial);
    EXPECT_EQ(afsmc::final_value(r), final);
  };
  expect_ends(ConstantReference{2.0}, 2.0, 2.0);
  expect_ends(StepReference{1.0, 4.0, 2.0}, 1.0, 4.0);
  expect_ends(RampReference{1.0, 0.5, 2.0, 3.0}, 1.0, 3.0);
  expect_ends(RampReference{1.0, 0.5, 2.0}, 1.0, kInf);
  expect_ends(RampReference{1.0, -0.5, 2.0, -kInf}, 1.0, -kInf);
  expect_ends(RampReference{1.0, 0.0, 2.0}, 1.0, 1.0);  // rate 0: constant, final unused
  expect_ends(ScheduleReference{1.0, {{0, 5}, {10, -2}}, 1, 1}, 1.0, -2.0);
  expect_ends(ScheduleReference{1.0, {}}, 1.0, 1.0);
  expect_ends(ProfileReference{{{0, 3}, {1, 7}, {2, 5}}}, 3.0, 5.0);
  // They agree with sample() far before and far after everything.
  const ReferenceSignal r = ScheduleReference{1.0, {{0, 5}, {10, -2}}, 1, 1};
  EXPECT_EQ(sample(r, -1e6).value, afsmc::initial_value(r));
  EXPECT_EQ(sample(r, 1e6).value, afsmc::final_value(r));
}

}  // namespace
