#include "afsmc_io/acceptance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "afsmc/math/angle.hpp"

namespace afsmc::io {

bool Acceptance::passed() const noexcept {
  return finite && std::all_of(channels.begin(), channels.end(),
                               [](const ChannelAcceptance& c) { return c.passed; });
}

const ChannelAcceptance& Acceptance::channel(std::string_view name) const {
  for (const auto& c : channels)
    if (c.name == name) return c;
  throw std::out_of_range("no channel '" + std::string(name) + "' in the acceptance");
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The steady stretches of a reference: between its transitions, [end_k, begin_{k+1}).
std::vector<TimeInterval> steady_stretches(std::vector<TimeInterval> moving) {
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

}  // namespace

Acceptance evaluate_acceptance(const sim::Run& run) {
  Acceptance a;
  const Trajectory& tr = run.trajectory();
  const sim::AcceptanceSpec& spec = run.acceptance();
  a.settle_s = spec.settle_s;
  const auto t = tr.column("t");
  for (const std::string& name : run.plant_columns())
    for (const double v : tr.column(name))
      a.finite = a.finite && std::isfinite(v);
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    const sim::ChannelSpec& ch = run.channel(c);
    const auto display = [&](double x) { return ch.angle ? rad2deg(x) : x; };
    ChannelAcceptance r;
    r.name = ch.name;
    r.unit = ch.angle ? "deg" : ch.unit;
    r.tolerance = spec.tolerance.at(c);
    const auto y = tr.column(ch.output), ref = tr.column(ch.reference);
    const auto u = tr.column(ch.actuator);
    const auto error = [&](std::size_t i) {
      return display(ch.angle ? ssa(ref[i] - y[i]) : ref[i] - y[i]);
    };
    r.final_error = t.empty() ? kNaN : error(t.size() - 1);
    r.max_settled_error = std::isfinite(spec.settle_s) ? 0.0 : kNaN;
    r.held_from_s = kNaN;
    bool judged = false;  // a run with no sample in any steady stretch has not held anything
    for (const TimeInterval& stretch : steady_stretches(run.transitions(c))) {
      // Samples of the stretch: begin ≤ t < end.
      const auto first = std::lower_bound(t.begin(), t.end(), stretch.begin) - t.begin();
      const auto last = std::lower_bound(t.begin(), t.end(), stretch.end) - t.begin();
      if (first >= last) continue;
      judged = true;
      double held = kNaN;
      for (auto i = last; i-- > first;) {
        if (!(std::abs(error(static_cast<std::size_t>(i))) <= r.tolerance)) break;
        held = t[static_cast<std::size_t>(i)];
      }
      const double deadline =
          std::max(stretch.begin, t[static_cast<std::size_t>(first)]) + spec.settle_s;
      if (!std::isfinite(held) || held > deadline) r.passed = false;
      if (std::isfinite(spec.settle_s))
        for (auto i = first; i < last; ++i)
          if (t[static_cast<std::size_t>(i)] >= deadline)
            r.max_settled_error =
                std::max(r.max_settled_error, std::abs(error(static_cast<std::size_t>(i))));
      r.held_from_s = held;
    }
    if (!judged) r.passed = false;
    for (const double v : u)
      r.max_abs_actuator = std::max(r.max_abs_actuator, std::abs(v));
    if (!(r.max_abs_actuator <= ch.actuator_limit * (1.0 + 1e-12))) r.passed = false;
    a.channels.push_back(std::move(r));
  }
  return a;
}

}  // namespace afsmc::io
