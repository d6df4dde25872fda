#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace afsmc::io {

//! The p-quantile (0 ≤ p ≤ 1) of `sorted` (ascending, finite, non-empty) by linear interpolation
//! between order statistics (Hyndman & Fan type 7, numpy's default): position p·(n − 1).
[[nodiscard]] double quantile_of_sorted(std::span<const double> sorted, double p) noexcept;

//! What a campaign reports for one metric over its runs.
struct SampleSummary {
  std::int64_t count = 0;    //!< values summarized (those that are not NaN)
  std::int64_t missing = 0;  //!< NaN values (e.g. a settling time of a run that never settled)
  double mean = 0, std = 0;  //!< sample mean and standard deviation (n − 1; 0 for one value)
  //! The 95 % confidence interval of the mean: mean ± t(0.975, n − 1)·std/√n (Student's t;
  //! NaN for fewer than 2 values).
  double ci95_lo = 0, ci95_hi = 0;
  double min = 0, p5 = 0, p50 = 0, p95 = 0, max = 0;
  double worst = 0;               //!< see summarize()
  std::int64_t worst_index = -1;  //!< the run index of `worst`; −1 when count = 0
};

//! Summary of `values` (run i's value at `indices[i]`): NaN values are counted as missing, the
//! others summarized (mean/std by Welford's update in index order, so the result is independent
//! of how the runs were scheduled). `worst` is the largest value, or, when `signed_error`, the
//! value of largest magnitude (ties: the lowest run index). Statistics are NaN when count = 0.
[[nodiscard]] SampleSummary summarize(std::span<const double> values,
                                      std::span<const std::int64_t> indices, bool signed_error);

//! The 0.975 quantile of Student's t with `dof` ≥ 1 degrees of freedom (Boost.Math).
[[nodiscard]] double student_t_975(std::int64_t dof);

//! The two-sided p-value of Wilcoxon's signed-rank test that the differences are symmetric
//! about 0: zero differences dropped (Wilcoxon's convention), tied magnitudes given their mean
//! rank; exact (the distribution of W⁺ over the 2ⁿ sign patterns, by counting) for n ≤ 60
//! non-zero differences, the normal approximation with the tie correction and a continuity
//! correction above. 1 when every difference is 0; NaN for an empty input or a NaN in it.
[[nodiscard]] double wilcoxon_signed_rank_p(std::span<const double> differences);

//! Two controllers flown on the same conditions: the values of one metric, pair by pair.
struct PairedSummary {
  std::int64_t pairs = 0;    //!< pairs where both have a value
  SampleSummary a, b;        //!< each side over those pairs
  SampleSummary difference;  //!< a − b over the pairs, with its 95 % interval
  double wilcoxon_p = 0;     //!< wilcoxon_signed_rank_p of the differences
};

//! The paired summary of a[i] against b[i] (i in index order; a pair with a NaN on either side is
//! left out).
[[nodiscard]] PairedSummary paired_summary(std::span<const double> a, std::span<const double> b);

}  // namespace afsmc::io
