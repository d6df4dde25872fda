#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/laws/law.hpp"
#include "afsmc/reference/reference_signal.hpp"
#include "afsmc/sim/channel_metrics.hpp"
#include "afsmc/sim/run_status.hpp"
#include "afsmc/sim/sampled_loop.hpp"
#include "afsmc/sim/trajectory.hpp"

namespace afsmc::sim {

//! What a run must do to pass, per channel: the error r − y (ssa for angles) held within the
//! channel's tolerance, in every stretch where its reference is steady, from settle_s after the
//! stretch begins (+inf: by the stretch's end) until it ends.
struct AcceptanceSpec {
  std::vector<double> tolerance;  //!< per channel, in its unit; angles in degrees
  double settle_s = std::numeric_limits<double>::infinity();
};

//! A run of any plant, behind one interface: what the writers, comparisons and campaigns need.
//! The step loop inside is the plant's own SampledLoop (run() calls it directly; the interface
//! costs one virtual call per run, or per step through step()).
class Run {
 public:
  Run() = default;
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;
  virtual ~Run() = default;

  //! One control period; false once finished or diverged.
  virtual bool step() noexcept = 0;
  //! To the end; `progress(fraction)` about every 1 % of the run.
  virtual void run(const std::function<void(double)>& progress) = 0;
  void run() {
    run([](double) {});
  }

  [[nodiscard]] virtual const Trajectory& trajectory() const noexcept = 0;
  [[nodiscard]] virtual const RunStatus& status() const noexcept = 0;
  [[nodiscard]] virtual std::int64_t control_steps() const noexcept = 0;
  [[nodiscard]] virtual std::size_t channel_count() const noexcept = 0;
  [[nodiscard]] virtual const ChannelSpec& channel(std::size_t c) const = 0;
  [[nodiscard]] virtual ChannelMetricsResult metrics(std::size_t c) const noexcept = 0;
  //! The intervals during which channel c's reference moves (acceptance windows).
  [[nodiscard]] virtual std::vector<TimeInterval> transitions(std::size_t c) const = 0;
  //! Channel c's law, its parameters and final state (metrics.json).
  virtual void report(std::size_t c, ReportSink& sink) const = 0;
  //! The trajectory columns of the plant (its true state, actuators, disturbances).
  [[nodiscard]] virtual std::span<const std::string> plant_columns() const noexcept = 0;
  //! Those of them no controller can change (disturbances).
  [[nodiscard]] virtual std::span<const std::string> disturbance_columns() const noexcept = 0;
  [[nodiscard]] virtual const AcceptanceSpec& acceptance() const noexcept = 0;
};

//! A SampledLoop as a Run.
template <Plant P, Autopilot<P> A>
class LoopRun final : public Run {
 public:
  LoopRun(SampledLoop<P, A> loop, AcceptanceSpec acceptance)
      : loop_(std::move(loop)), acceptance_(std::move(acceptance)) {
    loop_.plant().columns(plant_columns_);
    loop_.plant().disturbance_columns(disturbance_columns_);
  }

  bool step() noexcept override { return loop_.step(); }
  void run(const std::function<void(double)>& progress) override { loop_.run(progress); }
  [[nodiscard]] const Trajectory& trajectory() const noexcept override {
    return loop_.trajectory();
  }
  [[nodiscard]] const RunStatus& status() const noexcept override { return loop_.status(); }
  [[nodiscard]] std::int64_t control_steps() const noexcept override {
    return loop_.timing().steps;
  }
  [[nodiscard]] std::size_t channel_count() const noexcept override { return P::channel_count; }
  [[nodiscard]] const ChannelSpec& channel(std::size_t c) const override {
    return loop_.plant().channel(c);
  }
  [[nodiscard]] ChannelMetricsResult metrics(std::size_t c) const noexcept override {
    return loop_.metrics(c);
  }
  [[nodiscard]] std::vector<TimeInterval> transitions(std::size_t c) const override {
    return afsmc::transitions(loop_.references()[c]);
  }
  void report(std::size_t c, ReportSink& sink) const override { loop_.autopilot().report(c, sink); }

  [[nodiscard]] std::span<const std::string> plant_columns() const noexcept override {
    return plant_columns_;
  }
  [[nodiscard]] std::span<const std::string> disturbance_columns() const noexcept override {
    return disturbance_columns_;
  }
  [[nodiscard]] const AcceptanceSpec& acceptance() const noexcept override { return acceptance_; }

  [[nodiscard]] const SampledLoop<P, A>& loop() const noexcept { return loop_; }

 private:
  SampledLoop<P, A> loop_;
  AcceptanceSpec acceptance_;
  std::vector<std::string> plant_columns_;
  std::vector<std::string> disturbance_columns_;
};

}  // namespace afsmc::sim
