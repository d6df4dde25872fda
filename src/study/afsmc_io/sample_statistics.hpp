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

}  // namespace afsmc::io
