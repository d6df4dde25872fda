#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/estimation/linear_kalman_filter.hpp"
#include "afsmc/parameter_error.hpp"
#include "afsmc/random.hpp"

namespace afsmc::chain {

//! The sensors of a chain plant with N states: at every `every`-th control period each state is
//! read as truth + σ_i·N(0, 1), the reading held in between; σ_i = 0 reads it exactly. Each
//! state's noise has its own NormalGenerator, seeded from a SplitMix64 of the run's seed XOR a
//! fixed tag. Without noise and at every period it passes the state through and draws nothing.
//! A value type; measure() allocates nothing.
template <int N>
class ChainSensors {
 public:
  using Reading = std::array<double, N>;
  //! "chainsns" in ASCII: a stream of its own.
  static constexpr std::uint64_t kStreamTag = 0x636861696e736e73ULL;

  //! Exact, every period.
  ChainSensors() = default;
  //! `sigma` per state (≥ 0), sampled every `every` ≥ 1 control periods. Throws ParameterError
  //! ("noise", "rate_hz").
  ChainSensors(const Reading& sigma, int every, std::uint64_t seed)
      : sigma_(sigma), every_(every), generators_(make_generators(seed)) {
    for (double s : sigma)
      require(std::isfinite(s) && s >= 0.0, "noise", "every value must be >= 0");
    require(every >= 1, "rate_hz",
            "its period 1/rate must be an integer multiple of the control period");
    for (double s : sigma)
      active_ = active_ || s != 0.0;
    active_ = active_ || every != 1;
  }

  [[nodiscard]] bool active() const noexcept { return active_; }
  [[nodiscard]] const Reading& sigma() const noexcept { return sigma_; }
  [[nodiscard]] int every() const noexcept { return every_; }

  //! The reading of the true state `truth` at this control period.
  template <class State>
  [[nodiscard]] Reading measure(const State& truth) noexcept {
    if (!active_ || period_ % every_ == 0)
      for (int i = 0; i < N; ++i) {
        const auto k = static_cast<std::size_t>(i);
        held_[k] = truth[i] + (sigma_[k] != 0.0 ? sigma_[k] * generators_[k]() : 0.0);
      }
    ++period_;
    return held_;
  }

 private:
  static std::array<NormalGenerator, N> make_generators(std::uint64_t seed) {
    return make_generators(seed, std::make_index_sequence<N>{});
  }
  template <std::size_t... I>
  static std::array<NormalGenerator, N> make_generators(std::uint64_t seed,
                                                        std::index_sequence<I...> /*states*/) {
    SplitMix64 streams(seed ^ kStreamTag);
    return {((void)I, NormalGenerator(streams()))...};  // in order: a braced list is sequenced
  }

  Reading sigma_{};
  int every_ = 1;
  bool active_ = false;
  Reading held_{};
  std::int64_t period_ = 0;
  std::array<NormalGenerator, N> generators_ = make_generators(0);
};

//! The estimator of a chain plant (a sim::Estimator of ChainPlant): pass-through, or a linear
//! Kalman filter (estimation::LinearKalmanFilter) on the nominal model q̇ = f(q, u) linearized at
//! the origin, q̇ ≈ f(0, 0) + A·q + B·u (A, B by central differences), with white noise of the
//! stated intensities on each state's derivative; every state measured with its sensor's
//! variance, at the samples the sensors take (predicting in between). The input over a period
//! is the mean of the actuator's positions at its ends. It starts at the first reading, with the
//! sensors' variances. Logs `<state>_hat` per state when filtering. estimate() allocates
//! nothing.
template <class Model>
class ChainNavigation {
 public:
  static constexpr int N = Model::N;
  using Reading = std::array<double, N>;
  using Filter = estimation::LinearKalmanFilter<N, N>;

  //! Pass-through.
  ChainNavigation() = default;

  //! The Kalman filter on `nominal`: `process_noise` per state, `sensor_sigma` (each > 0) the
  //! measurement noise, sampled every `every` control periods of Ts. Throws ParameterError
  //! ("process_noise", "noise").
  ChainNavigation(const Model& nominal, const std::vector<double>& process_noise,
                  const Reading& sensor_sigma, int every, double Ts)
      : every_(every) {
    require(process_noise.size() == static_cast<std::size_t>(N), "process_noise",
            "needs one value per state");
    for (double s : sensor_sigma)
      require(s > 0.0, "noise",
              "the Kalman filter needs every state's sensor noise > 0 (its measurement "
              "variance)");
    estimation::LinearModel<N, N> m;
    constexpr double h = 1e-6;
    using State = typename Model::State;
    const State zero = State::Zero();
    for (int j = 0; j < N; ++j) {
      const State e = State::Unit(j) * h;
      m.A.col(j) = (nominal.dynamics(e, 0.0) - nominal.dynamics(-e, 0.0)) / (2.0 * h);
    }
    m.B = (nominal.dynamics(zero, h) - nominal.dynamics(zero, -h)) / (2.0 * h);
    m.c = nominal.dynamics(zero, 0.0);
    for (int i = 0; i < N; ++i) {
      const auto k = static_cast<std::size_t>(i);
      m.Q(i, i) = process_noise[k] * process_noise[k];
      m.measured[k] = i;
      m.R[k] = sensor_sigma[k] * sensor_sigma[k];
    }
    filter_.emplace(m, Ts);
  }

  [[nodiscard]] bool filtering() const noexcept { return filter_.has_value(); }

  [[nodiscard]] Reading estimate(const Reading& m, double u) noexcept {
    if (!filter_) return m;
    if (period_ == 0) {
      typename Filter::Vector x;
      typename Filter::Matrix P = Filter::Matrix::Zero();
      for (int i = 0; i < N; ++i) {
        x[i] = m[static_cast<std::size_t>(i)];
        P(i, i) = filter_->measurement_variance(i);
      }
      filter_->initialize(x, P);
    } else {
      filter_->predict(0.5 * (u_ + u));
      if (period_ % every_ == 0)
        for (int i = 0; i < N; ++i)
          filter_->update(i, m[static_cast<std::size_t>(i)]);
    }
    u_ = u;
    ++period_;
    for (int i = 0; i < N; ++i)
      estimate_[static_cast<std::size_t>(i)] = filter_->state()[i];
    return estimate_;
  }

  void columns(std::vector<std::string>& names) const {
    if (!filter_) return;
    for (const char* n : Model::state_columns)
      names.push_back(std::string(n) + "_hat");
  }
  void log(double*& row) const noexcept {
    if (!filter_) return;
    for (double v : estimate_)
      *row++ = v;
  }

  [[nodiscard]] const std::optional<Filter>& filter() const noexcept { return filter_; }

 private:
  std::optional<Filter> filter_;
  int every_ = 1;
  double u_ = 0.0;
  Reading estimate_{};
  std::int64_t period_ = 0;
};

}  // namespace afsmc::chain
