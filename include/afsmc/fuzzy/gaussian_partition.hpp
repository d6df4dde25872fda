#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "afsmc/fuzzy/rule_vector.hpp"
#include "afsmc/parameter_error.hpp"

namespace afsmc {

//! Gaussian fuzzy sets A^r on the sliding variable s: μ_r(s) = exp(−((s − c_r)/σ_r)²), Eq. (40).
struct GaussianPartition {
  RuleVector centres;  //!< c_r, one per rule [unit of s]
  RuleVector widths;   //!< σ_r > 0 [unit of s]

  //! n sets with centres evenly spaced over [−s_max, s_max] and widths equal to the spacing
  //! (docs/design.md §5.2); n = 1 gives one set at 0 of width s_max.
  [[nodiscard]] static GaussianPartition evenly_spaced(int n, double s_max) {
    require(
        n >= 1 && n <= kMaxRules, "rules",
        "rule count must be in [1, " + std::to_string(kMaxRules) + "], got " + std::to_string(n));
    require_positive(s_max, "s_max");
    GaussianPartition p;
    p.centres.resize(n);
    p.widths.resize(n);
    const double spacing = n > 1 ? 2.0 * s_max / (n - 1) : s_max;
    for (int r = 0; r < n; ++r) {
      p.centres[r] = n > 1 ? -s_max + spacing * r : 0.0;
      p.widths[r] = spacing;
    }
    return p;
  }

  [[nodiscard]] int size() const noexcept { return static_cast<int>(centres.size()); }

  //! Throws ParameterError naming the first bad entry.
  void validate() const {
    require(size() >= 1, "partition.centres", "rule count must be >= 1, got 0");
    require(widths.size() == centres.size(), "partition.widths",
            "needs one width per centre: " + std::to_string(widths.size()) + " widths for " +
                std::to_string(centres.size()) + " centres");
    for (int r = 0; r < size(); ++r) {
      require_finite(centres[r], "partition.centres[" + std::to_string(r) + "]");
      require_positive(widths[r], "partition.widths[" + std::to_string(r) + "]");
    }
  }

  //! μ_r(s), Eq. (40).
  [[nodiscard]] double membership(int r, double s) const noexcept {
    const double x = (s - centres[r]) / widths[r];
    return std::exp(-x * x);
  }

  //! Normalized firing strengths w_r = μ_r / Σ μ, Eq. (42): Σ w = 1, 0 ≤ w ≤ 1 for every s that is
  //! not NaN, also where every μ_r underflows (|s| large) and at s = ±∞, where w tends to the
  //! set that dominates asymptotically (the widest; among equals, the outermost towards s).
  //! Computed as a log-sum-exp (exponents shifted by their maximum). s = NaN gives NaN weights
  //! (the controllers reject a NaN s before it gets here). Allocates nothing.
  [[nodiscard]] RuleVector firing_strengths(double s) const noexcept {
    const int n = size();
    if (std::isnan(s)) return RuleVector::Constant(n, std::numeric_limits<double>::quiet_NaN());
    RuleVector w(n);
    double e_max = -std::numeric_limits<double>::infinity();
    for (int r = 0; r < n; ++r) {
      const double x = (s - centres[r]) / widths[r];
      w[r] = -x * x;
      e_max = std::max(e_max, w[r]);
    }
    if (!std::isfinite(e_max)) return asymptotic_strengths(s);  // |s| beyond ~1e154·σ, or ±∞
    double sum = 0.0;
    for (int r = 0; r < n; ++r) {
      w[r] = std::exp(w[r] - e_max);
      sum += w[r];
    }
    w /= sum;  // sum >= 1: the maximal term is exp(0)
    return w;
  }

 private:
  [[nodiscard]] RuleVector asymptotic_strengths(double s) const noexcept {
    const int n = size();
    const double direction = s < 0.0 ? -1.0 : 1.0;
    int best = 0;
    for (int r = 1; r < n; ++r) {
      const bool wider = widths[r] > widths[best];
      const bool outer =
          widths[r] == widths[best] && direction * centres[r] > direction * centres[best];
      if (wider || outer) best = r;
    }
    RuleVector w = RuleVector::Zero(n);
    w[best] = 1.0;
    return w;
  }
};

}  // namespace afsmc
