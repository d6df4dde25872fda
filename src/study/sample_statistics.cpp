#include "afsmc_io/sample_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace afsmc::io {

double quantile_of_sorted(std::span<const double> sorted, double p) noexcept {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double position = std::clamp(p, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(lo);
  return sorted[lo] + fraction * (sorted[hi] - sorted[lo]);
}

SampleSummary summarize(std::span<const double> values, std::span<const std::int64_t> indices,
                        bool signed_error) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  SampleSummary s;
  std::vector<double> finite;
  finite.reserve(values.size());
  double mean = 0, m2 = 0, worst_key = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (std::isnan(v)) {
      ++s.missing;
      continue;
    }
    finite.push_back(v);
    ++s.count;
    const double delta = v - mean;
    mean += delta / static_cast<double>(s.count);
    m2 += delta * (v - mean);
    const double key = signed_error ? std::abs(v) : v;
    if (key > worst_key) {
      worst_key = key;
      s.worst = v;
      s.worst_index = indices[i];
    }
  }
  if (s.count == 0) {
    s.mean = s.std = s.min = s.p5 = s.p50 = s.p95 = s.max = s.worst = kNaN;
    return s;
  }
  s.mean = mean;
  s.std = s.count > 1 ? std::sqrt(m2 / static_cast<double>(s.count - 1)) : 0.0;
  std::sort(finite.begin(), finite.end());
  s.min = finite.front();
  s.max = finite.back();
  s.p5 = quantile_of_sorted(finite, 0.05);
  s.p50 = quantile_of_sorted(finite, 0.50);
  s.p95 = quantile_of_sorted(finite, 0.95);
  return s;
}

}  // namespace afsmc::io
