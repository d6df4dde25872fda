#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <stdexcept>
#include <vector>

namespace afsmc {

//! A periodic multisine d_k = Σᵢ aᵢ·cos(2π·mᵢ·k/N + φᵢ) over N samples: one excitation that
//! measures a frequency response at every excited bin mᵢ at once (Pintelon & Schoukens, "System
//! Identification: A Frequency Domain Approach", 2nd ed., 2012, ch. 2). The bins are spaced
//! logarithmically from m = 2 to the last below N/2 (the Nyquist frequency), all amplitudes
//! equal, with Schroeder's phases φᵢ = −π·i·(i − 1)/n, which keep the crest factor low (Schroeder,
//! IEEE Trans. Inf. Theory 16(1), 1970). Over a whole period the bins are orthogonal: the DFT of
//! a steady response at bin mᵢ is the response to component i alone (plus what is not linear).
struct Multisine {
  std::int64_t period = 0;         //!< N samples
  std::vector<std::int64_t> bins;  //!< mᵢ, ascending; ωᵢ = 2π·mᵢ/(N·Ts)
  double amplitude = 0;            //!< aᵢ, equal for all
  std::vector<double> phase;       //!< φᵢ [rad]

  //! At most `count` log-spaced bins (fewer when N/2 has fewer), of RMS value `rms` in all:
  //! aᵢ = rms·√(2/n). std::invalid_argument for N < 8, count < 1 or a non-positive rms.
  [[nodiscard]] static Multisine log_spaced(std::int64_t N, int count, double rms) {
    if (N < 8 || count < 1 || !(rms > 0) || !std::isfinite(rms))
      throw std::invalid_argument("Multisine: needs N ≥ 8 samples, a count ≥ 1 and an rms > 0");
    Multisine m;
    m.period = N;
    const std::int64_t top = (N - 1) / 2;  // the last bin below Nyquist
    const double ratio =
        count > 1 ? std::pow(static_cast<double>(top) / 2.0, 1.0 / (count - 1)) : 1.0;
    for (int i = 0; i < count; ++i) {
      const auto b = static_cast<std::int64_t>(std::llround(2.0 * std::pow(ratio, i)));
      if (b > top) break;
      if (m.bins.empty() || b > m.bins.back()) m.bins.push_back(b);
    }
    const auto n = static_cast<double>(m.bins.size());
    m.amplitude = rms * std::sqrt(2.0 / n);
    for (std::size_t i = 0; i < m.bins.size(); ++i) {
      const auto j = static_cast<double>(i + 1);
      m.phase.push_back(-std::numbers::pi * j * (j - 1.0) / n);
    }
    return m;
  }

  //! d_k (periodic in N).
  [[nodiscard]] double value(std::int64_t k) const noexcept {
    double d = 0.0;
    for (std::size_t i = 0; i < bins.size(); ++i) {
      const auto phase_k =
          static_cast<double>((bins[i] * k) % period) / static_cast<double>(period);
      d += amplitude * std::cos(2.0 * std::numbers::pi * phase_k + phase[i]);
    }
    return d;
  }
};

//! X(m) = Σₙ x[n]·e^(−2πi·m·n/N) over the N samples of x, at each of `bins` (a DFT at a few bins,
//! direct: N·bins operations).
[[nodiscard]] inline std::vector<std::complex<double>> dft_at(std::span<const double> x,
                                                              std::span<const std::int64_t> bins) {
  const auto N = static_cast<std::int64_t>(x.size());
  std::vector<std::complex<double>> X;
  X.reserve(bins.size());
  for (const std::int64_t m : bins) {
    std::complex<double> sum = 0.0;
    for (std::int64_t n = 0; n < N; ++n) {
      const auto turn = static_cast<double>((m * n) % N) / static_cast<double>(N);
      sum += x[static_cast<std::size_t>(n)] * std::polar(1.0, -2.0 * std::numbers::pi * turn);
    }
    X.push_back(sum);
  }
  return X;
}

}  // namespace afsmc
