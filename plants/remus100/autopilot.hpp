#pragma once

#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/control/servo_compensator.hpp"
#include "plants/remus100/depth_channel.hpp"
#include "plants/remus100/heading_channel.hpp"
#include "plants/remus100/vehicle.hpp"

namespace afsmc::plants::remus100 {

//! The REMUS depth and heading autopilot (a sim::Autopilot of Vehicle): the two channels run
//! independently each control period, on the same measurement. With a servo model, each
//! channel's law output δ* is carried through the servo by a ServoCompensator (its command from
//! δ* and the fin's encoder).
class Autopilot {
 public:
  //! The laws' outputs are the fins' commands (ideal fins assumed).
  Autopilot(DepthChannel depth, HeadingChannel heading)
      : depth_(std::move(depth)), heading_(std::move(heading)) {}
  //! Through the servo model `servo` at the control period Ts [s].
  Autopilot(DepthChannel depth, HeadingChannel heading, const ServoCompensatorParameters& servo,
            double Ts)
      : depth_(std::move(depth)),
        heading_(std::move(heading)),
        stern_(std::in_place, servo, Ts),
        rudder_(std::in_place, servo, Ts) {}

  FinVector step(double /*t*/, const Measurement& m, std::span<const ReferenceSample> r,
                 double Ts) noexcept {
    const LawOutput d = depth_.step(m, r[Vehicle::depth], Ts);
    const LawOutput h = heading_.step(m, r[Vehicle::heading], Ts);
    star_ = {d.u, h.u};
    if (!stern_) return star_;
    return {stern_->step(d.u, m.delta_s), rudder_->step(h.u, m.delta_r)};
  }

  void columns(std::vector<std::string>& names) const {
    depth_.columns(names);
    heading_.columns(names);
    if (stern_)
      for (const char* n : {"delta_s_star", "delta_r_star", "delta_s_filtered", "delta_r_filtered"})
        names.emplace_back(n);
  }
  void log(double*& row) const noexcept {
    depth_.log(row);
    heading_.log(row);
    if (stern_) {
      *row++ = star_[FinIndex::stern];
      *row++ = star_[FinIndex::rudder];
      *row++ = stern_->filtered();
      *row++ = rudder_->filtered();
    }
  }
  void report(std::size_t channel, ReportSink& sink) const {
    if (channel == Vehicle::depth)
      depth_.report(sink);
    else
      heading_.report(sink);
  }

  //! Channel c's last law step and its band of s (sim::SlidingDiagnostics): s_p of Eq. (80) and
  //! s_y of Eq. (86), both in rad/s.
  [[nodiscard]] sim::SlidingSample sliding(std::size_t channel) const noexcept {
    return channel == Vehicle::depth ? depth_.law().sliding() : heading_.law().sliding();
  }
  [[nodiscard]] sim::SlidingSpec sliding_spec(std::size_t channel) const {
    return (channel == Vehicle::depth ? depth_.law() : heading_.law()).sliding_spec("rad/s");
  }
  //! Channel c's law and its columns by role (sim::Run::law).
  [[nodiscard]] sim::LawSummary law_summary(std::size_t channel) const {
    return (channel == Vehicle::depth ? depth_.law() : heading_.law()).summary();
  }

  [[nodiscard]] const DepthChannel& depth() const noexcept { return depth_; }
  [[nodiscard]] const HeadingChannel& heading() const noexcept { return heading_; }

 private:
  DepthChannel depth_;
  HeadingChannel heading_;
  std::optional<ServoCompensator> stern_, rudder_;
  FinVector star_ = FinVector::Zero();  // the laws' outputs δ* at the last step
};

static_assert(sim::Autopilot<Autopilot, Vehicle>);

}  // namespace afsmc::plants::remus100
