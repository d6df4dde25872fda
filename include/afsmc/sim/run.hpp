#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/reference/reference_signal.hpp"
#include "afsmc/report_sink.hpp"
#include "afsmc/sim/acceptance_monitor.hpp"
#include "afsmc/sim/channel_metrics.hpp"
#include "afsmc/sim/law_summary.hpp"
#include "afsmc/sim/row_sink.hpp"
#include "afsmc/sim/run_status.hpp"
#include "afsmc/sim/sampled_loop.hpp"
#include "afsmc/sim/trajectory.hpp"

namespace afsmc::sim {

//! A run of any plant, behind one interface: what the writers, comparisons and campaigns need.
//! The step loop inside is the plant's own SampledLoop (run() calls it directly; the interface
//! costs one virtual call per run, or per step through step()). Its logged rows stream to the
//! sinks attached before it starts; it judges its acceptance on the fly (an AcceptanceMonitor
//! sink of its own), so a run holds no log unless record() asks it to.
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

  //! Sends every logged row to `sink` (sim::RowSink; it must outlive the run). Before the first
  //! step only: std::logic_error after.
  virtual void attach(RowSink& sink) = 0;
  //! Keeps the whole log in memory (preallocated for max_rows()) and returns it; before the
  //! first step only. For in-process analysis: tests, benchmarks, scripting.
  virtual const Trajectory& record() = 0;
  //! Keeps (default) or skips the actuator spectra (spectrum()): a campaign that writes no run
  //! folder skips them. Before the first step only: std::logic_error after.
  virtual void keep_spectra(bool on) = 0;
  //! Breaks the loop at a channel's command (SampledLoop::break_loop, sim::LoopBreak); before
  //! the first step only.
  virtual void break_loop(LoopBreak b) = 0;
  //! The broken loop's record; none when the loop is closed.
  [[nodiscard]] virtual const LoopBreak* loop_break() const noexcept = 0;
  //! The rows kept by record(); empty without it.
  [[nodiscard]] virtual const Trajectory& trajectory() const noexcept = 0;
  //! The columns of a logged row, in order.
  [[nodiscard]] virtual std::span<const std::string> columns() const noexcept = 0;
  //! The most rows the run logs; rows() of them logged so far.
  [[nodiscard]] virtual std::size_t max_rows() const noexcept = 0;
  [[nodiscard]] virtual std::int64_t rows() const noexcept = 0;
  [[nodiscard]] virtual const RunStatus& status() const noexcept = 0;
  [[nodiscard]] virtual std::int64_t control_steps() const noexcept = 0;
  [[nodiscard]] virtual std::size_t channel_count() const noexcept = 0;
  [[nodiscard]] virtual const ChannelSpec& channel(std::size_t c) const = 0;
  [[nodiscard]] virtual ChannelMetricsResult metrics(std::size_t c) const noexcept = 0;
  //! Channel c's sliding and Lyapunov diagnostics (none when its autopilot has no sliding laws)
  //! and the band and unit of s they use.
  [[nodiscard]] virtual std::optional<SlidingDiagnosticsResult> sliding(
      std::size_t c) const noexcept = 0;
  [[nodiscard]] virtual const SlidingSpec& sliding_spec(std::size_t c) const noexcept = 0;
  //! The power spectral density of channel c's actual actuator (Welch, over the run so far).
  [[nodiscard]] virtual SpectrumResult spectrum(std::size_t c) const noexcept = 0;
  //! Channel c's actual actuator and command at the control rate over the run's last control
  //! periods (sim::ActuatorWindow); no samples when the spectra are not kept.
  [[nodiscard]] virtual ActuatorWindowResult actuator_window(std::size_t c) const noexcept = 0;
  //! The intervals during which channel c's reference moves (acceptance windows).
  [[nodiscard]] virtual std::vector<TimeInterval> transitions(std::size_t c) const = 0;
  //! Channel c's law, its parameters and final state (metrics.json).
  virtual void report(std::size_t c, ReportSink& sink) const = 0;
  //! Channel c's law and its columns by role (empty when its autopilot logs no law).
  [[nodiscard]] virtual LawSummary law(std::size_t c) const = 0;
  //! The trajectory columns of the plant (its true state, actuators, disturbances).
  [[nodiscard]] virtual std::span<const std::string> plant_columns() const noexcept = 0;
  //! Those of them no controller can change (disturbances).
  [[nodiscard]] virtual std::span<const std::string> disturbance_columns() const noexcept = 0;
  //! The plant's columns in words, symbols and units (sim::ColumnInfo): the generic figures'
  //! words (a plant with figures of its own draws them with its own), the units of Python's
  //! Trajectory.units; none when the plant declares none.
  [[nodiscard]] virtual std::span<const ColumnInfo> column_info() const noexcept = 0;
  //! The acceptance verdict on the rows logged so far (the run's, once it has ended).
  [[nodiscard]] virtual Acceptance acceptance() const = 0;
};

//! A SampledLoop as a Run.
template <Plant P, Autopilot<P> A, Estimator<P> E = PassThroughEstimator<P>>
class LoopRun final : public Run {
 public:
  LoopRun(SampledLoop<P, A, E> loop, AcceptanceSpec acceptance)
      : loop_(std::move(loop)), acceptance_(make_monitor(loop_, std::move(acceptance))) {
    loop_.plant().columns(plant_columns_);
    loop_.plant().disturbance_columns(disturbance_columns_);
    if constexpr (requires { loop_.plant().column_info(column_info_); })
      loop_.plant().column_info(column_info_);
    loop_.attach(acceptance_);
  }
  LoopRun(const LoopRun&) = delete;  // its loop sends rows to its own monitor
  LoopRun& operator=(const LoopRun&) = delete;
  LoopRun(LoopRun&&) = delete;
  LoopRun& operator=(LoopRun&&) = delete;
  ~LoopRun() override = default;

  bool step() noexcept override { return loop_.step(); }
  void run(const std::function<void(double)>& progress) override { loop_.run(progress); }
  void attach(RowSink& sink) override { loop_.attach(sink); }
  const Trajectory& record() override { return loop_.record(); }
  void keep_spectra(bool on) override { loop_.keep_spectra(on); }
  void break_loop(LoopBreak b) override { loop_.break_loop(std::move(b)); }
  [[nodiscard]] const LoopBreak* loop_break() const noexcept override { return loop_.loop_break(); }
  [[nodiscard]] const Trajectory& trajectory() const noexcept override {
    return loop_.trajectory();
  }
  [[nodiscard]] std::span<const std::string> columns() const noexcept override {
    return loop_.columns();
  }
  [[nodiscard]] std::size_t max_rows() const noexcept override { return loop_.max_rows(); }
  [[nodiscard]] std::int64_t rows() const noexcept override { return loop_.rows(); }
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
  [[nodiscard]] std::optional<SlidingDiagnosticsResult> sliding(
      std::size_t c) const noexcept override {
    return loop_.sliding(c);
  }
  [[nodiscard]] const SlidingSpec& sliding_spec(std::size_t c) const noexcept override {
    return loop_.sliding_spec(c);
  }
  [[nodiscard]] SpectrumResult spectrum(std::size_t c) const noexcept override {
    return loop_.spectrum(c);
  }
  [[nodiscard]] ActuatorWindowResult actuator_window(std::size_t c) const noexcept override {
    return loop_.actuator_window(c);
  }
  [[nodiscard]] std::vector<TimeInterval> transitions(std::size_t c) const override {
    return afsmc::transitions(loop_.references()[c]);
  }
  void report(std::size_t c, ReportSink& sink) const override { loop_.autopilot().report(c, sink); }
  [[nodiscard]] LawSummary law(std::size_t c) const override {
    if constexpr (requires { loop_.autopilot().law_summary(c); })
      return loop_.autopilot().law_summary(c);
    else
      return {};
  }

  [[nodiscard]] std::span<const std::string> plant_columns() const noexcept override {
    return plant_columns_;
  }
  [[nodiscard]] std::span<const ColumnInfo> column_info() const noexcept override {
    return column_info_;
  }
  [[nodiscard]] std::span<const std::string> disturbance_columns() const noexcept override {
    return disturbance_columns_;
  }
  [[nodiscard]] Acceptance acceptance() const override { return acceptance_.result(); }

  [[nodiscard]] const SampledLoop<P, A, E>& loop() const noexcept { return loop_; }

 private:
  static AcceptanceMonitor make_monitor(const SampledLoop<P, A, E>& loop, AcceptanceSpec spec) {
    std::vector<ChannelSpec> channels;
    std::vector<std::vector<TimeInterval>> stretches;
    for (std::size_t c = 0; c < P::channel_count; ++c) {
      channels.push_back(loop.plant().channel(c));
      stretches.push_back(steady_stretches(afsmc::transitions(loop.references()[c])));
    }
    std::vector<std::string> plant_columns;
    loop.plant().columns(plant_columns);
    // The last row's time, as the loop computes it (k·Ts): the end of the last stretch.
    spec.end_s = static_cast<double>(loop.timing().steps) * loop.timing().Ts;
    return {std::move(channels), std::move(stretches), std::move(spec), std::move(plant_columns)};
  }

  SampledLoop<P, A, E> loop_;
  AcceptanceMonitor acceptance_;
  std::vector<std::string> plant_columns_;
  std::vector<std::string> disturbance_columns_;
  std::vector<ColumnInfo> column_info_;
};

}  // namespace afsmc::sim
