#pragma once

#include <array>
#include <cstdint>

#include "afsmc/parameter_error.hpp"
#include "afsmc/random.hpp"

namespace afsmc::plants::remus100 {

//! What the autopilots measure at each control period (SI units, radians).
struct Measurement {
  double z = 0;      //!< depth [m], positive down
  double theta = 0;  //!< pitch θ [rad]
  double q = 0;      //!< pitch rate [rad/s]
  double psi = 0;    //!< heading ψ [rad]
  double r = 0;      //!< yaw rate [rad/s]
};

//! Standard deviations of the Gaussian white noise on each measured quantity; 0 = exact.
struct SensorNoiseParameters {
  double z = 0;      //!< [m]
  double theta = 0;  //!< [rad]
  double q = 0;      //!< [rad/s]
  double psi = 0;    //!< [rad]
  double r = 0;      //!< [rad/s]

  [[nodiscard]] std::array<double, 5> as_array() const noexcept { return {z, theta, q, psi, r}; }
  [[nodiscard]] bool any() const noexcept {
    for (const double s : as_array())
      if (s != 0.0) return true;
    return false;
  }

  //! Throws ParameterError naming the offending standard deviation.
  void validate() const {
    require_non_negative(z, "z");
    require_non_negative(theta, "theta");
    require_non_negative(q, "q");
    require_non_negative(psi, "psi");
    require_non_negative(r, "r");
  }
};

//! Sensor noise: each control period, independent N(0, σ²) samples added to each measured
//! quantity with σ > 0 (a quantity with σ = 0 is passed through exactly, and draws nothing).
//! Each quantity has its own NormalGenerator, so that switching one on leaves the others'
//! realizations unchanged. Their seeds come from a SplitMix64 seeded with the run's seed XOR a
//! fixed tag, a stream apart from the one the ocean current expands the same seed with:
//! turning noise on changes no current realization. A value type; measure() allocates nothing.
class SensorNoise {
 public:
  //! "sensors" in ASCII: separates this stream from the current's (which uses the seed itself).
  static constexpr std::uint64_t kStreamTag = 0x73656e736f727321ULL;

  //! Throws ParameterError (see SensorNoiseParameters::validate).
  SensorNoise(const SensorNoiseParameters& p, std::uint64_t seed)
      : sigma_(p.as_array()), active_(p.any()), generators_(make_generators(seed)) {
    p.validate();
  }

  [[nodiscard]] bool active() const noexcept { return active_; }

  //! The measurement the controllers see for the true values `truth`.
  [[nodiscard]] Measurement measure(const Measurement& truth) noexcept {
    if (!active_) return truth;
    Measurement m = truth;
    double* values[] = {&m.z, &m.theta, &m.q, &m.psi, &m.r};
    for (std::size_t i = 0; i < sigma_.size(); ++i)
      if (sigma_[i] != 0.0) *values[i] += sigma_[i] * generators_[i]();
    return m;
  }

 private:
  static std::array<NormalGenerator, 5> make_generators(std::uint64_t seed) {
    SplitMix64 streams(seed ^ kStreamTag);
    const auto next = [&streams] { return NormalGenerator(streams()); };
    return {next(), next(), next(), next(), next()};
  }

  std::array<double, 5> sigma_;
  bool active_;
  std::array<NormalGenerator, 5> generators_;
};

}  // namespace afsmc::plants::remus100
