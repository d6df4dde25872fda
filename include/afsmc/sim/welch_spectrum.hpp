#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>

#include "afsmc/math/fft.hpp"
#include "afsmc/parameter_error.hpp"

namespace afsmc::sim {

//! The one-sided power spectral density of a signal sampled every Ts, averaged over a run by
//! Welch's method (the result of WelchSpectrum). Bin k is the frequency f_k = k·Δf, Δf = 1/(n·Ts),
//! k = 0 … n/2; its density P_k [unit²/Hz]. Σ P_k·Δf is the signal's mean square about the
//! segments' means (Parseval): the variance, for a stationary signal.
struct SpectrumResult {
  static constexpr std::size_t max_segment = 2048;  //!< the longest segment n [samples]
  static constexpr std::size_t max_bins = max_segment / 2 + 1;

  double sample_period = std::numeric_limits<double>::quiet_NaN();  //!< Ts [s]
  std::size_t segment = 0;    //!< segment length n [samples], a power of two; 0: no spectrum
  std::int64_t segments = 0;  //!< segments averaged; 0: too short a run (no spectrum)
  std::array<double, max_bins> psd{};  //!< P_k [unit²/Hz], k < bins()

  [[nodiscard]] std::size_t bins() const noexcept { return segment == 0 ? 0 : segment / 2 + 1; }
  [[nodiscard]] double resolution() const noexcept {
    return 1.0 / (static_cast<double>(segment) * sample_period);
  }
  [[nodiscard]] double frequency(std::size_t k) const noexcept {
    return static_cast<double>(k) * resolution();
  }
  [[nodiscard]] double nyquist() const noexcept { return 0.5 / sample_period; }
  //! Σ P_k·Δf over the bins with from ≤ f_k < to [unit²]; NaN without segments. The Nyquist bin
  //! counts for `to` beyond the Nyquist frequency.
  [[nodiscard]] double band_power(double from, double to) const noexcept {
    if (segments == 0) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0;
    for (std::size_t k = 0; k < bins(); ++k) {
      const double f = frequency(k);
      if (f >= from && (f < to || (k + 1 == bins() && to > f))) sum += psd[k];
    }
    return sum * resolution();
  }
};

//! Welch's averaged periodogram of a signal u sampled once per control period, computed online:
//! segments of n samples overlapping by half, each with its mean removed and a periodic Hann
//! window w_j = ½ − ½·cos(2πj/n), transformed (Radix2Fft) and their |X_k|² averaged; scaled so
//! that P_k = c_k·Ts·|X_k|² / Σw_j² (c_k = 2 but at 0 and n/2). The segment is the longest power of
//! two up to 2048 samples that leaves a run of `samples` at least seven segments (n ≥ 16; a shorter
//! run has none). Memory is fixed (≈ 56 KB): no allocation, none in update(). A non-finite
//! sample ends the accumulation (the segments before it stay).
class WelchSpectrum {
 public:
  static constexpr std::size_t max_segment = SpectrumResult::max_segment;
  using Fft = Radix2Fft<max_segment>;

  //! `sample_period` Ts > 0 [s]; `samples` the updates the run will make (its control periods).
  WelchSpectrum(double sample_period, std::int64_t samples) : sample_period_(sample_period) {
    require_positive(sample_period, "sample_period");
    const auto quarter = static_cast<std::size_t>(std::max<std::int64_t>(samples / 4, 0));
    n_ = std::min(max_segment, quarter < 16 ? 0 : std::bit_floor(quarter));
    Fft::prepare();
    double sum_w2 = 0.0;
    for (std::size_t j = 0; j < n_; ++j) {
      window_[j] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(j) /
                                        static_cast<double>(n_));
      sum_w2 += window_[j] * window_[j];
    }
    scale_ = n_ > 0 ? sample_period / sum_w2 : 0.0;
    until_segment_ = n_;
  }

  //! Records the next sample.
  void update(double u) noexcept {
    if (n_ == 0 || broken_) return;
    if (!std::isfinite(u)) {
      broken_ = true;
      return;
    }
    ring_[next_] = u;
    next_ = next_ + 1 == n_ ? 0 : next_ + 1;
    if (--until_segment_ == 0) {
      add_segment();
      until_segment_ = n_ / 2;
    }
  }

  //! The averaged density so far.
  [[nodiscard]] SpectrumResult result() const noexcept {
    SpectrumResult r;
    r.sample_period = sample_period_;
    r.segment = n_;
    r.segments = segments_;
    if (segments_ == 0) return r;
    const std::size_t half = n_ / 2;
    for (std::size_t k = 0; k <= half; ++k) {
      const double c = k == 0 || k == half ? 1.0 : 2.0;
      r.psd[k] = c * scale_ * power_[k] / static_cast<double>(segments_);
    }
    return r;
  }

 private:
  // The last n samples, oldest first: mean removed, windowed, transformed, |X_k|² accumulated.
  void add_segment() noexcept {
    // The ring holds the last n samples; the oldest is at next_.
    double mean = 0.0;
    for (std::size_t j = 0; j < n_; ++j)
      mean += ring_[j];
    mean /= static_cast<double>(n_);
    const std::size_t first = n_ - next_;  // samples from next_ to the end of the ring
    for (std::size_t j = 0; j < first; ++j)
      re_[j] = (ring_[next_ + j] - mean) * window_[j];
    for (std::size_t j = first; j < n_; ++j)
      re_[j] = (ring_[j - first] - mean) * window_[j];
    std::fill_n(im_.begin(), n_, 0.0);
    Fft::forward(std::span(re_.data(), n_), std::span(im_.data(), n_));
    for (std::size_t k = 0; k <= n_ / 2; ++k)
      power_[k] += re_[k] * re_[k] + im_[k] * im_[k];
    ++segments_;
  }

  double sample_period_;
  std::size_t n_ = 0;
  double scale_ = 0.0;
  std::size_t next_ = 0;           // where the next sample goes in the ring
  std::size_t until_segment_ = 0;  // samples until the next segment is complete
  std::int64_t segments_ = 0;
  bool broken_ = false;
  std::array<double, max_segment> ring_{};
  std::array<double, max_segment> window_{};
  std::array<double, max_segment> re_{}, im_{};
  std::array<double, max_segment / 2 + 1> power_{};
};

}  // namespace afsmc::sim
