#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "afsmc/math/angle.hpp"
#include "afsmc/reference/reference_signal.hpp"
#include "afsmc/sim/channel_spec.hpp"
#include "afsmc/sim/row_sink.hpp"

namespace afsmc::sim {

//! What a run must do to pass, per channel: the error r − y (ssa for angles) held within the
//! channel's tolerance in every stretch where its reference is steady, over the stretch's judged
//! window: from the earlier of settle_s after the stretch begins and hold_s before it ends (the
//! run's end for the last one) to its end — the whole stretch if it is shorter than hold_s.
//! hold_s = 0 with settle_s = +inf judges the last sample only.
struct AcceptanceSpec {
  std::vector<double> tolerance;  //!< per channel, in its unit; angles in degrees
  double settle_s = std::numeric_limits<double>::infinity();
  double hold_s = 0;  //!< the final window of each stretch that must be held [s]
  //! A plant column that must end within ±limit of zero (e.g. a cart–pole's pole angle θ at the
  //! end of the run): its column, the limit in the unit shown (degrees for an angle), and whether
  //! it is an angle (compared as the smallest signed angle, in degrees).
  struct FinalBound {
    std::string column;
    double limit = 0;
    bool angle = false;
  };
  std::vector<FinalBound> finals;
  //! The time of the run's last row (the end of its last stretch); +inf: unknown, hold_s then
  //! judges the stretches that end before it only. LoopRun sets it from the loop's timing.
  double end_s = std::numeric_limits<double>::infinity();
};

//! One channel's verdict. Errors and tolerance in the channel's display unit (degrees for
//! angles, else its SI unit).
struct ChannelAcceptance {
  std::string name;      //!< "depth"
  std::string unit;      //!< "m", "deg"
  double tolerance = 0;  //!< allowed |r − y|
  //! From this logged time on the error stays within tolerance to the end of the last steady
  //! stretch of the reference (the end of the run for a constant one); NaN if not at its end.
  double held_from_s = 0;
  //! Where the last steady stretch's judged window begins: held_from_s must not be later.
  double judged_from_s = 0;
  double final_error = 0;        //!< r − y at the last logged sample
  double max_settled_error = 0;  //!< max |r − y| over the judged windows (NaN: none judged)
  double max_abs_actuator = 0;   //!< largest actual actuator deflection [its SI unit]
  bool passed = true;            //!< held in every steady stretch, actuator within its limit
};

//! One final bound's verdict (AcceptanceSpec::FinalBound): the column's value at the last
//! logged sample, in the unit of the limit.
struct FinalAcceptance {
  std::string column;  //!< e.g. "theta"
  std::string unit;    //!< "deg" for an angle, else ""
  double limit = 0;
  double final_value = std::numeric_limits<double>::quiet_NaN();
  bool passed = false;
};

//! The acceptance of a run: every channel holds its reference within tolerance over the judged
//! window of every steady stretch of the reference (AcceptanceSpec); the plant's columns stay
//! finite; every actuator within its limit; every final bound held at the last sample.
struct Acceptance {
  std::vector<ChannelAcceptance> channels;
  std::vector<FinalAcceptance> finals;
  double settle_s = 0;
  double hold_s = 0;
  bool finite = true;  //!< no NaN or infinity in the plant's columns
  [[nodiscard]] bool passed() const noexcept {
    return finite &&
           std::all_of(channels.begin(), channels.end(),
                       [](const ChannelAcceptance& c) { return c.passed; }) &&
           std::all_of(finals.begin(), finals.end(),
                       [](const FinalAcceptance& f) { return f.passed; });
  }
  //! The channel named `name`; throws std::out_of_range if there is none.
  [[nodiscard]] const ChannelAcceptance& channel(std::string_view name) const {
    for (const auto& c : channels)
      if (c.name == name) return c;
    throw std::out_of_range("no channel '" + std::string(name) + "' in the acceptance");
  }
};

//! The steady stretches of a reference: between its transitions (the intervals during which it
//! moves), [end_k, begin_{k+1}), from −∞ to +∞ for a constant one.
[[nodiscard]] inline std::vector<TimeInterval> steady_stretches(std::vector<TimeInterval> moving) {
  std::sort(moving.begin(), moving.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.begin < b.begin; });
  std::vector<TimeInterval> steady;
  double from = -std::numeric_limits<double>::infinity();
  for (const TimeInterval& m : moving) {
    if (m.begin > from) steady.push_back({from, m.begin});
    from = std::max(from, m.end);
  }
  if (from < std::numeric_limits<double>::infinity())
    steady.push_back({from, std::numeric_limits<double>::infinity()});
  return steady;
}

//! Judges a run's acceptance row by row as it is logged (a sim::RowSink), so that no trajectory
//! is kept: per channel it follows the steady stretch the sample lies in (begin ≤ t < end),
//! when the error last entered the tolerance there (held_from_s), the largest error over the
//! stretch's judged window (from its deadline on: AcceptanceSpec), the largest actuator, and the
//! last error. result() may be asked at any time; it closes the open stretch in a copy.
class AcceptanceMonitor final : public RowSink {
 public:
  //! `channels` and `stretches` (steady stretches per channel) in channel order; `plant_columns`
  //! the columns whose finiteness is judged.
  AcceptanceMonitor(std::vector<ChannelSpec> channels,
                    std::vector<std::vector<TimeInterval>> stretches, AcceptanceSpec spec,
                    std::vector<std::string> plant_columns)
      : channels_(std::move(channels)),
        spec_(std::move(spec)),
        plant_column_names_(std::move(plant_columns)) {
    if (stretches.size() != channels_.size() || spec_.tolerance.size() != channels_.size())
      throw std::invalid_argument("acceptance: one tolerance and one reference per channel");
    if (!(spec_.hold_s >= 0.0) || std::isinf(spec_.hold_s))
      throw std::invalid_argument("acceptance: hold_s must be finite and >= 0");
    for (std::size_t c = 0; c < channels_.size(); ++c) {
      State s;
      s.stretches = std::move(stretches[c]);
      s.verdict.name = channels_[c].name;
      s.verdict.unit = channels_[c].angle ? "deg" : channels_[c].unit;
      s.verdict.tolerance = spec_.tolerance[c];
      s.verdict.final_error = kNaN;
      s.verdict.max_settled_error = kNaN;
      s.verdict.held_from_s = kNaN;
      s.verdict.judged_from_s = kNaN;
      state_.push_back(std::move(s));
    }
  }

  void header(std::span<const std::string> names) override {
    const auto index = [&](const std::string& name) {
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) throw std::invalid_argument("acceptance: no column '" + name + "'");
      return static_cast<std::size_t>(it - names.begin());
    };
    t_ = index("t");
    for (std::size_t c = 0; c < channels_.size(); ++c) {
      state_[c].y = index(channels_[c].output);
      state_[c].r = index(channels_[c].reference);
      state_[c].u = index(channels_[c].actuator);
    }
    plant_columns_.clear();
    for (const std::string& name : plant_column_names_)
      plant_columns_.push_back(index(name));
    final_columns_.clear();
    for (const AcceptanceSpec::FinalBound& f : spec_.finals)
      final_columns_.push_back(index(f.column));
    final_values_.assign(final_columns_.size(), kNaN);
  }

  void row(std::span<const double> v) noexcept override {
    for (const std::size_t i : plant_columns_)
      finite_ = finite_ && std::isfinite(v[i]);
    for (std::size_t f = 0; f < final_columns_.size(); ++f)
      final_values_[f] =
          spec_.finals[f].angle ? rad2deg(ssa(v[final_columns_[f]])) : v[final_columns_[f]];
    const double t = v[t_];
    for (std::size_t c = 0; c < channels_.size(); ++c) {
      State& s = state_[c];
      const double e = error(c, v[s.r], v[s.y]);
      s.verdict.final_error = e;
      s.verdict.max_abs_actuator = std::max(s.verdict.max_abs_actuator, std::abs(v[s.u]));
      while (s.next < s.stretches.size() && t >= s.stretches[s.next].end)
        close(s), ++s.next;
      if (s.next == s.stretches.size() || t < s.stretches[s.next].begin) continue;
      if (!s.open) {
        s.open = true;
        s.judged = true;
        s.held = kNaN;
        s.deadline = deadline(s.stretches[s.next], t);
        s.verdict.judged_from_s = s.deadline;
      }
      if (std::abs(e) <= s.verdict.tolerance) {
        if (std::isnan(s.held)) s.held = t;
      } else {
        s.held = kNaN;
      }
      if (t >= s.deadline)
        s.verdict.max_settled_error = std::isnan(s.verdict.max_settled_error)
                                          ? std::abs(e)
                                          : std::max(s.verdict.max_settled_error, std::abs(e));
    }
  }

  [[nodiscard]] Acceptance result() const {
    Acceptance a;
    a.settle_s = spec_.settle_s;
    a.hold_s = spec_.hold_s;
    a.finite = finite_;
    for (std::size_t c = 0; c < channels_.size(); ++c) {
      State s = state_[c];
      close(s);
      if (!s.judged) s.verdict.passed = false;
      if (!(s.verdict.max_abs_actuator <= channels_[c].actuator_limit * (1.0 + 1e-12)))
        s.verdict.passed = false;
      a.channels.push_back(std::move(s.verdict));
    }
    for (std::size_t f = 0; f < spec_.finals.size(); ++f) {
      const AcceptanceSpec::FinalBound& b = spec_.finals[f];
      const double v = f < final_values_.size() ? final_values_[f] : kNaN;
      a.finals.push_back({b.column, b.angle ? "deg" : "", b.limit, v, std::abs(v) <= b.limit});
    }
    return a;
  }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  struct State {
    std::vector<TimeInterval> stretches;
    std::size_t next = 0;  // the stretch the samples are in or before
    std::size_t y = 0, r = 0, u = 0;
    bool open = false;    // a sample of stretch `next` has been seen
    bool judged = false;  // some stretch had a sample
    double held = kNaN, deadline = 0;
    ChannelAcceptance verdict;
  };

  // Where a stretch's judged window begins, its first sample at t: the earlier of settle_s after
  // it begins and hold_s before it ends (its end clipped to the run's), never before the sample.
  // The last stretch of a run of unknown end (+inf) is judged from settle_s on, or at its end.
  [[nodiscard]] double deadline(const TimeInterval& stretch, double t) const noexcept {
    const double first = std::max(stretch.begin, t);
    const double end = std::min(stretch.end, spec_.end_s);
    const double window = std::isfinite(end) ? std::max(first, end - spec_.hold_s) : kInf;
    return std::min(first + spec_.settle_s, window);
  }

  [[nodiscard]] double error(std::size_t c, double r, double y) const noexcept {
    return channels_[c].angle ? rad2deg(ssa(r - y)) : r - y;
  }

  // Ends the stretch whose samples have been seen: held to its end only if within tolerance
  // since a time no later than the deadline.
  static void close(State& s) noexcept {
    if (!s.open) return;
    s.open = false;
    if (!std::isfinite(s.held) || s.held > s.deadline) s.verdict.passed = false;
    s.verdict.held_from_s = s.held;
  }

  std::vector<ChannelSpec> channels_;
  AcceptanceSpec spec_;
  std::vector<std::string> plant_column_names_;
  std::vector<std::size_t> plant_columns_;
  std::vector<std::size_t> final_columns_;
  std::vector<double> final_values_;
  std::size_t t_ = 0;
  bool finite_ = true;
  std::vector<State> state_;
};

}  // namespace afsmc::sim
