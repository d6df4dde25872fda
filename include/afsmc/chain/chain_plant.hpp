#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/chain/chain_navigation.hpp"
#include "afsmc/sim/sampled_loop.hpp"

namespace afsmc::chain {

//! The physics of an under-actuated benchmark with one input u (a force or a torque): its true
//! state q (N values, in the order of `state_columns`, SI units and radians; `state_words` and
//! `input_words` say them in words for the figures), q̇ = dynamics(q, u)
//! with whatever the controller's nominal model does not know (a heavier mass, friction), the
//! channel it is flown on, and when a run has left the model's domain.
template <class B>
concept Benchmark = requires(const B& b, const typename B::State& q, double u) {
  requires std::same_as<typename B::State, Eigen::Matrix<double, B::N, 1>>;
  { B::state_columns } -> std::convertible_to<std::array<const char*, B::N>>;
  { B::state_words } -> std::convertible_to<std::array<std::array<const char*, 3>, B::N>>;
  { B::input_words } -> std::convertible_to<std::array<const char*, 2>>;
  { b.dynamics(q, u) }
  noexcept->std::same_as<typename B::State>;
  { B::channel_name } -> std::convertible_to<std::string_view>;
  { b.channel() } -> std::convertible_to<sim::ChannelSpec>;
  { b.divergence(q) }
  noexcept->std::same_as<const char*>;
};

//! A benchmark as the sampled loop flies it (a sim::Plant with one channel): the input is held
//! over the control period and clipped at the actuator's limit, then (with a time constant T > 0)
//! lagged, T·u̇ = sat(u_c) − u, exactly at each plant step; the autopilot measures the state
//! through ChainSensors (exactly, unless they are given noise or a rate). The log holds the
//! true state, the actual input and the commanded one.
template <Benchmark B>
class ChainPlant {
 public:
  static constexpr int N = B::N;
  using State = typename B::State;
  using Command = double;
  using Inputs = double;
  using Measurement = std::array<double, N>;
  static constexpr std::size_t channel_count = 1;

  //! Throws std::invalid_argument when the channel's output is not one of the state's columns,
  //! ParameterError ("actuator_time_constant_s") for a lag not >= 0.
  ChainPlant(B physics, State initial, ChainSensors<N> sensors = {},
             double actuator_time_constant = 0.0)
      : physics_(std::move(physics)),
        channel_(physics_.channel()),
        output_(output_index(channel_)),
        initial_(std::move(initial)),
        sensors_(sensors),
        lag_(actuator_time_constant) {
    require(std::isfinite(lag_) && lag_ >= 0.0, "actuator_time_constant_s", "must be >= 0");
  }

  [[nodiscard]] State initial_state() const { return initial_; }

  Inputs actuate(const Command& command, double h) noexcept {
    const double target = std::clamp(command, -channel_.actuator_limit, channel_.actuator_limit);
    if (lag_ == 0.0) {
      actual_ = target;
    } else {
      if (h != lag_h_) {  // the step is constant in a run: e^(−h/T) once
        lag_h_ = h;
        lag_gain_ = -std::expm1(-h / lag_);
      }
      actual_ += lag_gain_ * (target - actual_);
    }
    return actual_;
  }
  void derivative(const State& q, const Inputs& u, State& dq) const noexcept {
    dq = physics_.dynamics(q, u);
  }
  [[nodiscard]] Measurement measure(const State& q) noexcept { return sensors_.measure(q); }

  [[nodiscard]] const sim::ChannelSpec& channel(std::size_t /*c*/) const { return channel_; }
  //! The channel's output: the state's column that ChannelSpec::output names.
  [[nodiscard]] double output(const State& q, std::size_t /*c*/) const noexcept {
    return q[output_];
  }
  [[nodiscard]] double actuator(std::size_t /*c*/) const noexcept { return actual_; }
  [[nodiscard]] const char* divergence(const State& q) const noexcept {
    return physics_.divergence(q);
  }

  void columns(std::vector<std::string>& names) const {
    for (const char* n : B::state_columns)
      names.emplace_back(n);
    names.push_back(channel_.actuator);
    names.push_back(channel_.actuator + "_cmd");
  }
  void disturbance_columns(std::vector<std::string>& /*names*/) const {}
  void column_info(std::vector<sim::ColumnInfo>& info) const {
    for (int i = 0; i < N; ++i) {
      const auto& w = B::state_words[static_cast<std::size_t>(i)];
      info.push_back({B::state_columns[static_cast<std::size_t>(i)], w[0], w[1], w[2]});
    }
    const std::string symbol = B::input_words[1];
    info.push_back({channel_.actuator, B::input_words[0], symbol, channel_.actuator_unit});
    info.push_back({channel_.actuator + "_cmd", std::string(B::input_words[0]) + " commanded",
                    symbol + "_c", channel_.actuator_unit});
  }
  void log(const State& q, const Command& command, double*& row) const noexcept {
    for (int i = 0; i < N; ++i)
      *row++ = q[i];
    *row++ = actual_;
    *row++ = command;
  }

  [[nodiscard]] const B& physics() const noexcept { return physics_; }

 private:
  static int output_index(const sim::ChannelSpec& channel) {
    for (int i = 0; i < N; ++i)
      if (channel.output == B::state_columns[i]) return i;
    throw std::invalid_argument("chain plant: the channel's output '" + channel.output +
                                "' is not a column of its state");
  }

  B physics_;
  sim::ChannelSpec channel_;
  int output_;
  State initial_;
  ChainSensors<N> sensors_;
  double lag_ = 0.0;
  double lag_h_ = 0.0, lag_gain_ = 1.0;
  double actual_ = 0;
};

}  // namespace afsmc::chain
