#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "plants/remus100/depth_channel.hpp"
#include "plants/remus100/heading_channel.hpp"
#include "plants/remus100/vehicle.hpp"

namespace afsmc::plants::remus100 {

//! The REMUS depth and heading autopilot (a sim::Autopilot of Vehicle): the two channels run
//! independently each control period, on the same measurement.
class Autopilot {
 public:
  Autopilot(DepthChannel depth, HeadingChannel heading)
      : depth_(std::move(depth)), heading_(std::move(heading)) {}

  FinVector step(double /*t*/, const Measurement& m, std::span<const ReferenceSample> r,
                 double Ts) noexcept {
    const LawOutput d = depth_.step(m, r[Vehicle::depth], Ts);
    const LawOutput h = heading_.step(m, r[Vehicle::heading], Ts);
    return {d.u, h.u};
  }

  void columns(std::vector<std::string>& names) const {
    depth_.columns(names);
    heading_.columns(names);
  }
  void log(double*& row) const noexcept {
    depth_.log(row);
    heading_.log(row);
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
};

static_assert(sim::Autopilot<Autopilot, Vehicle>);

}  // namespace afsmc::plants::remus100
