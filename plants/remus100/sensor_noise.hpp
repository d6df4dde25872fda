#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "afsmc/parameter_error.hpp"
#include "afsmc/random.hpp"

namespace afsmc::plants::remus100 {

//! What the autopilots measure at each control period (SI units, radians).
struct Measurement {
  double z = 0;        //!< depth [m], positive down
  double theta = 0;    //!< pitch θ [rad]
  double q = 0;        //!< pitch rate [rad/s]
  double psi = 0;      //!< heading ψ [rad]
  double r = 0;        //!< yaw rate [rad/s]
  double delta_s = 0;  //!< stern-plane position, its servo's encoder [rad] (no sensor noise)
  double delta_r = 0;  //!< rudder position [rad]

  //! The quantities the sensors read (z, θ, q, ψ, r).
  [[nodiscard]] std::array<double, 5> as_array() const noexcept { return {z, theta, q, psi, r}; }
};

//! The sensors: per measured quantity Gaussian white noise (its standard deviation; 0 = exact),
//! a constant bias and a bias random walk, and per sensor how often it samples — the pressure
//! depth z, the attitude θ and ψ (an AHRS), the rates q and r (gyros) — in control periods
//! (1: every period; n: every n-th, the value held in between).
struct SensorNoiseParameters {
  double z = 0;        //!< noise [m]
  double theta = 0;    //!< [rad]
  double q = 0;        //!< [rad/s]
  double psi = 0;      //!< [rad]
  double r = 0;        //!< [rad/s]
  Measurement bias{};  //!< b(0) of each quantity, in its unit
  Measurement bias_walk{};  //!< σ_b ≥ 0 of b(t+Δ) = b(t) + σ_b·√Δ·N(0, 1), in its unit per √s
  int depth_every = 1;     //!< z sampled every n ≥ 1 control periods
  int attitude_every = 1;  //!< θ, ψ
  int rate_every = 1;      //!< q, r

  [[nodiscard]] std::array<double, 5> as_array() const noexcept { return {z, theta, q, psi, r}; }
  //! Per quantity, its sensor's sampling in control periods.
  [[nodiscard]] std::array<int, 5> every() const noexcept {
    return {depth_every, attitude_every, rate_every, attitude_every, rate_every};
  }
  [[nodiscard]] bool any() const noexcept {
    for (std::size_t i = 0; i < 5; ++i)
      if (as_array()[i] != 0.0 || bias.as_array()[i] != 0.0 || bias_walk.as_array()[i] != 0.0 ||
          every()[i] != 1)
        return true;
    return false;
  }

  //! Throws ParameterError naming the offending value.
  void validate() const {
    static constexpr std::array<const char*, 5> kNames = {"z", "theta", "q", "psi", "r"};
    for (std::size_t i = 0; i < 5; ++i) {
      require_non_negative(as_array()[i], kNames[i]);
      require(std::isfinite(bias.as_array()[i]), std::string(kNames[i]) + "_bias",
              "must be finite");
      require_non_negative(bias_walk.as_array()[i], std::string(kNames[i]) + "_bias_walk");
    }
    const char* why = "its period 1/rate must be an integer multiple of the control period";
    require(depth_every >= 1, "depth_every", why);
    require(attitude_every >= 1, "attitude_every", why);
    require(rate_every >= 1, "rate_every", why);
  }
};

//! The sensors of SensorNoiseParameters. At each control period k (one measure() call), a
//! quantity whose sensor samples then (k a multiple of its `every`) reads truth + bias + σ·N(0, 1),
//! its bias first advancing by σ_b·√(every·Ts)·N(0, 1) (from the second sample on); otherwise its
//! last reading is held. A quantity with nothing set is passed through exactly and draws nothing.
//! Each quantity's noise and bias walk have their own NormalGenerator, so that switching one on
//! leaves the others' realizations unchanged. Their seeds come from a SplitMix64 seeded with the
//! run's seed XOR a fixed tag (noise first, then the walks), a stream apart from the one the ocean
//! current expands the same seed with: turning sensors on changes no current realization. A value
//! type; measure() allocates nothing.
class SensorNoise {
 public:
  //! "sensors" in ASCII: separates this stream from the current's (which uses the seed itself).
  static constexpr std::uint64_t kStreamTag = 0x73656e736f727321ULL;

  //! Ts: the control period [s], between two measure() calls (default: the scenarios' default
  //! simulation.control_period_s); it scales the bias walks only. Throws ParameterError (see
  //! SensorNoiseParameters::validate; "Ts" when it is not > 0).
  SensorNoise(const SensorNoiseParameters& p, std::uint64_t seed, double Ts = 0.01)
      : sigma_(p.as_array()),
        bias_(p.bias.as_array()),
        walk_(p.bias_walk.as_array()),
        every_(p.every()),
        active_(p.any()),
        generators_(make_generators(seed)) {
    p.validate();
    require_positive(Ts, "Ts");
    for (std::size_t i = 0; i < 5; ++i)
      walk_step_[i] = walk_[i] * std::sqrt(every_[i] * Ts);
  }

  [[nodiscard]] bool active() const noexcept { return active_; }

  //! The measurement the controllers see for the true values `truth` at this control period.
  [[nodiscard]] Measurement measure(const Measurement& truth) noexcept {
    if (!active_) return truth;
    const std::array<double, 5> t = truth.as_array();
    for (std::size_t i = 0; i < 5; ++i) {
      if (period_ % every_[i] != 0) continue;  // held
      if (walk_[i] != 0.0 && period_ > 0) bias_[i] += walk_step_[i] * generators_[5 + i]();
      held_[i] = t[i] + bias_[i] + (sigma_[i] != 0.0 ? sigma_[i] * generators_[i]() : 0.0);
    }
    ++period_;
    return {held_[0], held_[1], held_[2], held_[3], held_[4]};
  }

 private:
  // The noise of each quantity (0–4), then its bias walk (5–9), in that order from the stream.
  static std::array<NormalGenerator, 10> make_generators(std::uint64_t seed) {
    SplitMix64 streams(seed ^ kStreamTag);
    const auto next = [&streams] { return NormalGenerator(streams()); };
    return {next(), next(), next(), next(), next(), next(), next(), next(), next(), next()};
  }

  std::array<double, 5> sigma_;
  std::array<double, 5> bias_;
  std::array<double, 5> walk_;
  std::array<int, 5> every_;
  bool active_;
  std::array<double, 5> walk_step_{};
  std::array<double, 5> held_{};
  std::int64_t period_ = 0;
  std::array<NormalGenerator, 10> generators_;
};

}  // namespace afsmc::plants::remus100
