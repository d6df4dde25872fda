#pragma once

// clang-format off
#include <boost/numeric/odeint.hpp>  // before its Eigen support
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
// clang-format on
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "afsmc/reference/reference_signal.hpp"
#include "afsmc/report_sink.hpp"
#include "afsmc/sim/actuator_window.hpp"
#include "afsmc/sim/channel_metrics.hpp"
#include "afsmc/sim/channel_spec.hpp"
#include "afsmc/sim/estimator.hpp"
#include "afsmc/sim/loop_break.hpp"
#include "afsmc/sim/loop_timing.hpp"
#include "afsmc/sim/row_sink.hpp"
#include "afsmc/sim/run_status.hpp"
#include "afsmc/sim/sliding_diagnostics.hpp"
#include "afsmc/sim/trajectory.hpp"
#include "afsmc/sim/welch_spectrum.hpp"

namespace afsmc::sim {

//! A plant the loop can fly: its state (an Eigen fixed-size vector, integrated by Boost.Odeint),
//! the command an autopilot gives it (held over a control period), the inputs its dynamics see
//! over one integration step (actuator positions, disturbances), what it lets an autopilot
//! measure, and its channels. `actuate(command, h)` advances the actuators and the disturbances
//! over [t, t + h) and returns what the dynamics see there; `derivative` is const; `measure` may
//! draw sensor noise; `log` writes the plant's columns (the true state), of which
//! `disturbance_columns` names those that no controller can change (a comparison checks that
//! they are equal across controllers). The step functions allocate nothing.
template <class P>
concept Plant = requires(P& p, const P& cp, const typename P::State& x, typename P::State& dx,
                         const typename P::Command& u, const typename P::Inputs& in, double h,
                         std::size_t c, double*& row, std::vector<std::string>& names) {
  requires std::default_initializable<typename P::State>;
  { P::channel_count } -> std::convertible_to<std::size_t>;
  { cp.initial_state() } -> std::convertible_to<typename P::State>;
  { p.actuate(u, h) }
  noexcept->std::same_as<typename P::Inputs>;
  { cp.derivative(x, in, dx) }
  noexcept;
  { p.measure(x) }
  noexcept->std::same_as<typename P::Measurement>;
  { cp.channel(c) } -> std::convertible_to<const ChannelSpec&>;
  { cp.output(x, c) }
  noexcept->std::same_as<double>;
  { cp.actuator(c) }
  noexcept->std::same_as<double>;
  { cp.divergence(x) }
  noexcept->std::same_as<const char*>;
  cp.columns(names);
  cp.disturbance_columns(names);
  { cp.log(x, u, row) }
  noexcept;
};

//! An autopilot for the plant P: at each sample t_k, from the measurement and the channels'
//! references (value and the derivatives the laws use), the command for [t_k, t_k + Ts). Its own
//! state lives in it; `log` writes its columns (what it computed at the last step); `report`
//! writes channel c's law and final state (metrics.json). `step` allocates nothing.
template <class A, class P>
concept Autopilot = requires(A& a, const A& ca, const typename P::Measurement& m,
                             std::span<const ReferenceSample> r, double t, double Ts, std::size_t c,
                             double*& row, std::vector<std::string>& names, ReportSink& sink) {
  { a.step(t, m, r, Ts) }
  noexcept->std::same_as<typename P::Command>;
  ca.columns(names);
  { ca.log(row) }
  noexcept;
  ca.report(c, sink);
};

//! An autopilot whose channels run sliding laws: channel c's last step (s, κ̂, clipped) and the
//! band of s it is judged by. Optional: the loop keeps sliding and Lyapunov diagnostics of the
//! autopilots that have it (sim::SlidingDiagnostics).
template <class A>
concept SlidingAutopilot = requires(const A& a, std::size_t c) {
  { a.sliding(c) }
  noexcept->std::same_as<SlidingSample>;
  { a.sliding_spec(c) } -> std::same_as<SlidingSpec>;
};

//! The sampled-data loop, written once for every plant (docs/architecture.md). Every control
//! period Ts, at t_k = k·Ts: the references are evaluated, the plant is measured, the estimator
//! turns the measurement (and the actuators' positions) into the estimate the autopilot computes
//! the command from, the channels' metrics and actuator spectra are updated with the true outputs
//! and the actual actuators, and (every log period) a row is logged: t, the plant's columns, the
//! references, the autopilot's columns, the estimator's. The command is then held (ZOH) over
//! [t_k, t_k + Ts) while the plant is integrated by RK4 (Boost.Odeint) at h = Ts/n, the actuators
//! and disturbances advancing every h. After the last step t_N = duration the final sample is
//! logged and the run finishes; a non-finite state, command or logged value (a row with one is
//! not written: the log ends at the last finite row), or the plant's own divergence check, stops
//! it.
//! With a computation delay D (LoopTiming::delay_steps plant steps), the command computed at t_k
//! reaches the actuators at t_k + D and holds until the next one arrives; before the first one
//! arrives, the actuators are commanded to where they start (the plant's initial actuator).
//! Logged rows go to the sinks attached (attach, record): the loop itself keeps no log, so its
//! memory does not grow with the run. step() allocates nothing (but for the reason of a
//! divergence).
template <Plant P, Autopilot<P> A, Estimator<P> E = PassThroughEstimator<P>>
class SampledLoop {
 public:
  static constexpr std::size_t C = P::channel_count;
  using State = typename P::State;
  using References = std::array<ReferenceSignal, C>;

  //! Throws ParameterError for channel metrics it cannot set up.
  SampledLoop(P plant, A autopilot, References references, const LoopTiming& timing,
              E estimator = E{})
      : plant_(std::move(plant)),
        autopilot_(std::move(autopilot)),
        estimator_(std::move(estimator)),
        references_(std::move(references)),
        timing_(timing),
        x_(plant_.initial_state()),
        metrics_(make_metrics()),
        spectra_(make_spectra()) {
    initial_command_ = actuators();
    pending_.fill(initial_command_);
    if constexpr (SlidingAutopilot<A>)
      for (std::size_t c = 0; c < C; ++c) {
        sliding_specs_[c] = autopilot_.sliding_spec(c);
        sliding_[c].emplace(sliding_specs_[c].band, timing_.duration);
      }
    names_.emplace_back("t");
    plant_.columns(names_);
    for (std::size_t c = 0; c < C; ++c)
      names_.push_back(plant_.channel(c).reference);
    autopilot_.columns(names_);
    estimator_.columns(names_);
    row_.assign(names_.size(), 0.0);
  }

  //! Sends every logged row to `sink` from now on (its header first). Before the first step
  //! only (std::logic_error after); the sink must outlive the loop's run.
  void attach(RowSink& sink) {
    if (k_ != 0) throw std::logic_error("SampledLoop::attach: the run has started");
    sink.header(names_);
    sinks_.push_back(&sink);
  }

  //! Keeps the whole log in memory, preallocated for every row the run can log (see Trajectory),
  //! and returns it. For analysis in-process; the writers stream instead. Idempotent.
  const Trajectory& record() {
    if (!recording_) {
      if (k_ != 0) throw std::logic_error("SampledLoop::record: the run has started");
      recorded_ = Trajectory(max_rows());
      recorded_.header(names_);
      recording_ = true;
    }
    return recorded_;
  }

  //! Whether the actuator spectra and busiest windows are kept (on by default; 6–8 % of a run's
  //! time, timing_core BM_WelchSpectrum200s). Off, spectrum() has no segments and
  //! actuator_window() no samples. Before the first step only (std::logic_error after).
  void keep_spectra(bool on) {
    if (k_ != 0) throw std::logic_error("SampledLoop::keep_spectra: the run has started");
    spectra_on_ = on;
  }

  //! The column names of a logged row: t, the plant's, the references, the autopilot's, the
  //! estimator's.
  [[nodiscard]] std::span<const std::string> columns() const noexcept { return names_; }
  //! The most rows a run logs (every log period and the final sample).
  [[nodiscard]] std::size_t max_rows() const noexcept {
    return static_cast<std::size_t>(timing_.steps / timing_.log_every) + 2;
  }
  //! Rows logged so far.
  [[nodiscard]] std::int64_t rows() const noexcept { return rows_; }

  //! One control period (see the class comment). False once the run has finished or diverged.
  bool step() noexcept {
    if (status_.code != RunStatus::Code::running) return false;
    const double t = static_cast<double>(k_) * timing_.Ts;
    std::array<ReferenceSample, C> r;
    for (std::size_t c = 0; c < C; ++c)
      r[c] = sample(references_[c], t);
    const auto estimate = estimator_.estimate(plant_.measure(x_), actuators());
    auto command = autopilot_.step(t, estimate, r, timing_.Ts);
    if (!all_finite(command)) return stop(t, non_finite_command(command));
    if (k_ % timing_.log_every == 0 || k_ == timing_.steps) {
      // A non-finite value is never data: the run ends at the last finite row.
      if (const char* column = log(t, command, r))
        return stop(t, std::string(column) + " is not finite");
    }
    for (std::size_t c = 0; c < C; ++c) {
      const double u = plant_.actuator(c);
      metrics_[c].update(t, timing_.Ts, plant_.output(x_, c), r[c].value, u);
      if (spectra_on_) {
        spectra_[c].update(u);
        windows_[c].update(t, u, component(command, c));
      }
    }
    if constexpr (SlidingAutopilot<A>)
      for (std::size_t c = 0; c < C; ++c)
        sliding_[c]->update(t, timing_.Ts, autopilot_.sliding(c));
    if (loop_break_) inject(command);

    if (k_ == timing_.steps) {
      status_ = {RunStatus::Code::finished, t, {}};
      return false;
    }
    pending_[static_cast<std::size_t>(k_ % kPending)] = command;
    for (int j = 0; j < timing_.substeps; ++j) {
      const auto inputs =
          plant_.actuate(timing_.delay_steps == 0 ? command : applied(j), timing_.h);
      stepper_.do_step(
          [&](const State& y, State& dydt, double) { plant_.derivative(y, inputs, dydt); }, x_,
          t + j * timing_.h, timing_.h);
    }
    ++k_;
    status_.t = static_cast<double>(k_) * timing_.Ts;
    const char* why = x_.allFinite() ? plant_.divergence(x_) : "the state is not finite";
    if (why != nullptr) status_ = {RunStatus::Code::diverged, status_.t, why};
    return status_.code == RunStatus::Code::running;
  }

  //! Breaks the loop at channel b.channel's command (sim::LoopBreak): from the first step on,
  //! b.injected[k] is added to the command computed at t_k (after it is logged: the log keeps
  //! the autopilot's), and both are recorded in loop_break(). Before the first step only
  //! (std::logic_error after); std::invalid_argument for a channel out of range or an injected
  //! signal that is not N + 1 finite samples.
  void break_loop(LoopBreak b) {
    if (k_ != 0) throw std::logic_error("SampledLoop::break_loop: the run has started");
    const auto n = static_cast<std::size_t>(timing_.steps + 1);
    if (b.channel >= C) throw std::invalid_argument("SampledLoop::break_loop: no such channel");
    if (b.injected.size() != n || !std::all_of(b.injected.begin(), b.injected.end(),
                                               [](double d) { return std::isfinite(d); }))
      throw std::invalid_argument(
          "SampledLoop::break_loop: the injected signal must be N + 1 finite samples");
    b.computed.assign(n, 0.0);
    b.applied.assign(n, 0.0);
    loop_break_ = std::move(b);
  }
  //! The broken loop's record; none when the loop is closed.
  [[nodiscard]] const LoopBreak* loop_break() const noexcept {
    return loop_break_ ? &*loop_break_ : nullptr;
  }

  //! Runs to the end; `progress(fraction)` is called about every 1 % of the run.
  template <typename Progress>
  void run(Progress&& progress) {
    const std::int64_t every = std::max<std::int64_t>(1, timing_.steps / 100);
    while (step())
      if (k_ % every == 0) progress(static_cast<double>(k_) / static_cast<double>(timing_.steps));
  }
  void run() {
    run([](double) {});
  }

  //! The rows kept by record() (none without it).
  [[nodiscard]] const Trajectory& trajectory() const noexcept { return recorded_; }
  [[nodiscard]] const RunStatus& status() const noexcept { return status_; }
  [[nodiscard]] const State& state() const noexcept { return x_; }
  [[nodiscard]] const P& plant() const noexcept { return plant_; }
  [[nodiscard]] const A& autopilot() const noexcept { return autopilot_; }
  [[nodiscard]] const E& estimator() const noexcept { return estimator_; }
  [[nodiscard]] const References& references() const noexcept { return references_; }
  [[nodiscard]] const LoopTiming& timing() const noexcept { return timing_; }
  [[nodiscard]] ChannelMetricsResult metrics(std::size_t c) const noexcept {
    return metrics_[c].result();
  }
  //! Channel c's sliding and Lyapunov diagnostics, and the spec they use; none when the
  //! autopilot is not a SlidingAutopilot.
  [[nodiscard]] std::optional<SlidingDiagnosticsResult> sliding(std::size_t c) const noexcept {
    return sliding_[c] ? std::optional(sliding_[c]->result()) : std::nullopt;
  }
  [[nodiscard]] const SlidingSpec& sliding_spec(std::size_t c) const noexcept {
    return sliding_specs_[c];
  }
  //! The power spectral density of channel c's actual actuator over the run so far (Welch).
  [[nodiscard]] SpectrumResult spectrum(std::size_t c) const noexcept {
    return spectra_[c].result();
  }
  //! Channel c's actual actuator and command over the last control periods of the run so far,
  //! at the control rate (sim::ActuatorWindow).
  [[nodiscard]] ActuatorWindowResult actuator_window(std::size_t c) const noexcept {
    return windows_[c].result();
  }

 private:
  [[nodiscard]] std::array<ChannelMetrics, C> make_metrics() const {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      return std::array<ChannelMetrics, C>{ChannelMetrics(metrics_config(I))...};
    }
    (std::make_index_sequence<C>{});
  }

  [[nodiscard]] std::array<WelchSpectrum, C> make_spectra() const {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      return std::array<WelchSpectrum, C>{
          ((void)I, WelchSpectrum(timing_.Ts, timing_.steps + 1))...};
    }
    (std::make_index_sequence<C>{});
  }

  // The step a channel's metrics are measured against: from its initial output to the value
  // of its reference at the end of the run.
  [[nodiscard]] ChannelMetricsConfig metrics_config(std::size_t c) const {
    const ChannelSpec& spec = plant_.channel(c);
    return {plant_.output(x_, c), sample(references_[c], timing_.duration).value,
            timing_.duration,     0.02,
            spec.angle,           spec.actuator_limit};
  }

  // Writes the row of t_k and appends it; the name of a non-finite column instead (nothing
  // appended).
  const char* log(double t, const typename P::Command& command,
                  const std::array<ReferenceSample, C>& r) noexcept {
    double* row = row_.data();
    *row++ = t;
    plant_.log(x_, command, row);
    for (std::size_t c = 0; c < C; ++c)
      *row++ = r[c].value;
    autopilot_.log(row);
    estimator_.log(row);
    for (std::size_t i = 0; i < row_.size(); ++i)
      if (!std::isfinite(row_[i])) return names_[i].c_str();
    for (RowSink* sink : sinks_)
      sink->row(row_);
    if (recording_) recorded_.row(row_);
    ++rows_;
    return nullptr;
  }

  // The command that reaches the actuators over plant step j of this period: the one computed
  // delay_steps plant steps earlier (its period's), or before the first, the initial one.
  [[nodiscard]] const typename P::Command& applied(int j) const noexcept {
    const std::int64_t n = k_ * timing_.substeps + j - timing_.delay_steps;
    if (n < 0) return initial_command_;
    return pending_[static_cast<std::size_t>((n / timing_.substeps) % kPending)];
  }

  // The actuators' positions now, as a command (the one that holds them where they are: before
  // the first step, the initial command).
  [[nodiscard]] typename P::Command actuators() const noexcept {
    typename P::Command u{};
    if constexpr (std::is_arithmetic_v<typename P::Command>) {
      u = plant_.actuator(0);
    } else {
      for (std::size_t c = 0; c < C; ++c)
        u(static_cast<Eigen::Index>(c)) = plant_.actuator(c);
    }
    return u;
  }

  // u_p,k = u_c,k + d_k on the broken channel, both recorded (break_loop).
  template <class Command>
  void inject(Command& command) noexcept {
    LoopBreak& b = *loop_break_;
    const auto k = static_cast<std::size_t>(k_);
    double* u = nullptr;
    if constexpr (std::is_arithmetic_v<Command>)
      u = &command;
    else
      u = &command(static_cast<Eigen::Index>(b.channel));
    b.computed[k] = *u;
    *u += b.injected[k];
    b.applied[k] = *u;
  }

  // Ends the run as diverged at t with `why` (the one allocation of such a run); false.
  bool stop(double t, std::string why) noexcept {
    status_ = {RunStatus::Code::diverged, t, std::move(why)};
    return false;
  }

  template <class D>
  static bool all_finite(const Eigen::DenseBase<D>& v) noexcept {
    return v.allFinite();
  }
  static bool all_finite(double v) noexcept { return std::isfinite(v); }
  template <class D>
  static double component(const Eigen::DenseBase<D>& v, std::size_t c) noexcept {
    return v(static_cast<Eigen::Index>(c));
  }
  static double component(double v, std::size_t /*c*/) noexcept { return v; }

  // Why a command is not finite: "the depth command is nan" (its first non-finite channel).
  template <class Command>
  [[nodiscard]] std::string non_finite_command(const Command& command) const {
    for (std::size_t c = 0; c < C; ++c) {
      const double u = component(command, c);
      if (!std::isfinite(u))
        return "the " + std::string(plant_.channel(c).name) + " command is " +
               (std::isnan(u) ? "nan"
                : u > 0       ? "+inf"
                              : "-inf");
    }
    return "the command is not finite";
  }

  // The last commands, for the computation delay: at most kMaxDelayPeriods periods back.
  static constexpr std::int64_t kPending = kMaxDelayPeriods + 2;

  P plant_;
  A autopilot_;
  E estimator_;
  References references_;
  LoopTiming timing_;
  State x_;
  std::array<ChannelMetrics, C> metrics_;
  std::array<WelchSpectrum, C> spectra_;
  std::array<ActuatorWindow, C> windows_{};
  typename P::Command initial_command_{};
  std::array<typename P::Command, kPending> pending_{};
  std::array<std::optional<SlidingDiagnostics>, C> sliding_;
  std::array<SlidingSpec, C> sliding_specs_;
  boost::numeric::odeint::runge_kutta4<State, double, State, double,
                                       boost::numeric::odeint::vector_space_algebra>
      stepper_;
  std::int64_t k_ = 0;
  RunStatus status_;
  std::vector<std::string> names_;
  std::vector<double> row_;
  std::vector<RowSink*> sinks_;
  std::int64_t rows_ = 0;
  Trajectory recorded_;
  bool recording_ = false;
  bool spectra_on_ = true;
  std::optional<LoopBreak> loop_break_;
};

}  // namespace afsmc::sim
