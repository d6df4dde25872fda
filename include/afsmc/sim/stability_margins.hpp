#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <vector>

namespace afsmc::sim {

//! The classical margins of a loop transfer L(jω) sampled on an ascending grid of frequencies
//! (measured by breaking the loop at the actuator command: sim::LoopBreak). Between two grid
//! points |L| and the unwrapped phase are interpolated linearly in log ω. A margin that no
//! crossover of the grid defines is +inf (−inf for the gain reduction), its frequency NaN.
struct StabilityMargins {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();

  //! The smallest −20·log₁₀|L| [dB] over the phase crossovers (∠L = −180° mod 360°) where
  //! |L| < 1: how much more gain the loop takes; and where it is.
  double gain_margin_db = inf;
  double gain_margin_at = nan;  //!< [rad/s]
  //! The −20·log₁₀|L| [dB] closest to 0 over the phase crossovers where |L| > 1 (a loop that
  //! stabilizes an unstable plant, as the REMUS's yaw): how much gain the loop may lose.
  double gain_reduction_db = -inf;
  double gain_reduction_at = nan;  //!< [rad/s]
  //! The smallest 180° + ∠L [deg] (wrapped to (−180°, 180°]) over the gain crossovers |L| = 1.
  double phase_margin_deg = inf;
  double crossover = nan;  //!< [rad/s], where that phase margin is
  //! The smallest added delay that puts a gain crossover on −180°: min PM/ω_c [s] (0 when a
  //! phase margin is not positive).
  double delay_margin_s = inf;
  //! max |1/(1 + L)| over the grid (its inverse is the distance from L to −1), and where.
  double peak_sensitivity = nan;
  double peak_sensitivity_at = nan;  //!< [rad/s]
};

//! ∠L [deg] along the grid, unwrapped: each value within 180° of the one before it.
[[nodiscard]] inline std::vector<double> unwrapped_phase_deg(
    std::span<const std::complex<double>> L) {
  std::vector<double> phase;
  phase.reserve(L.size());
  for (const std::complex<double>& l : L) {
    double p = std::arg(l) * 180.0 / std::numbers::pi;
    if (!phase.empty()) p -= 360.0 * std::round((p - phase.back()) / 360.0);
    phase.push_back(p);
  }
  return phase;
}

//! The margins of L sampled at `omega` (ascending, > 0). std::invalid_argument for fewer than
//! two points, sizes that differ or a grid that is not ascending and positive.
[[nodiscard]] inline StabilityMargins stability_margins(std::span<const double> omega,
                                                        std::span<const std::complex<double>> L) {
  const std::size_t n = omega.size();
  if (n < 2 || L.size() != n)
    throw std::invalid_argument("stability_margins: needs L at two or more frequencies");
  for (std::size_t i = 0; i < n; ++i)
    if (!(omega[i] > 0) || (i > 0 && !(omega[i] > omega[i - 1])) || !std::isfinite(L[i].real()) ||
        !std::isfinite(L[i].imag()) || L[i] == 0.0)
      throw std::invalid_argument(
          "stability_margins: the frequencies must ascend from > 0 and L be finite and non-zero");
  constexpr double deg = 180.0 / std::numbers::pi;
  const std::vector<double> phi = unwrapped_phase_deg(L);
  std::vector<double> w(n), g(n);  // log ω, log|L|
  for (std::size_t i = 0; i < n; ++i) {
    w[i] = std::log(omega[i]);
    g[i] = std::log(std::abs(L[i]));
  }
  const auto wrap180 = [](double a) { return a - 360.0 * std::ceil((a - 180.0) / 360.0); };
  StabilityMargins m;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const auto at = [&](double f) { return std::exp(w[i] + f * (w[i + 1] - w[i])); };
    // A gain crossover: log|L| through 0.
    if ((g[i] >= 0.0) != (g[i + 1] >= 0.0)) {
      const double f = g[i] / (g[i] - g[i + 1]);
      const double pm = wrap180(180.0 + phi[i] + f * (phi[i + 1] - phi[i]));
      const double wc = at(f);
      if (pm < m.phase_margin_deg) {
        m.phase_margin_deg = pm;
        m.crossover = wc;
      }
      m.delay_margin_s = std::min(m.delay_margin_s, pm > 0 ? pm / deg / wc : 0.0);
    }
    // Phase crossovers: (∠L + 180°)/360° through a whole number.
    const double q0 = (phi[i] + 180.0) / 360.0, q1 = (phi[i + 1] + 180.0) / 360.0;
    const auto first = static_cast<long>(std::ceil(std::min(q0, q1))),
               last = static_cast<long>(std::floor(std::max(q0, q1)));
    for (long k = first; k <= last && q0 != q1; ++k) {
      const double f = (static_cast<double>(k) - q0) / (q1 - q0);
      const double gm = -20.0 * (g[i] + f * (g[i + 1] - g[i])) / std::log(10.0);
      if (gm > 0 && gm < m.gain_margin_db) {
        m.gain_margin_db = gm;
        m.gain_margin_at = at(f);
      } else if (gm <= 0 && gm > m.gain_reduction_db) {
        m.gain_reduction_db = gm;
        m.gain_reduction_at = at(f);
      }
    }
  }
  m.peak_sensitivity = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = 1.0 / std::abs(1.0 + L[i]);
    if (s > m.peak_sensitivity) {
      m.peak_sensitivity = s;
      m.peak_sensitivity_at = omega[i];
    }
  }
  return m;
}

}  // namespace afsmc::sim
