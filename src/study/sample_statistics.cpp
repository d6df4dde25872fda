#include "afsmc_io/sample_statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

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
    s.mean = s.std = s.ci95_lo = s.ci95_hi = s.min = s.p5 = s.p50 = s.p95 = s.max = s.worst = kNaN;
    return s;
  }
  s.mean = mean;
  s.std = s.count > 1 ? std::sqrt(m2 / static_cast<double>(s.count - 1)) : 0.0;
  if (s.count > 1) {
    const double half =
        student_t_975(s.count - 1) * s.std / std::sqrt(static_cast<double>(s.count));
    s.ci95_lo = mean - half;
    s.ci95_hi = mean + half;
  } else {
    s.ci95_lo = s.ci95_hi = kNaN;
  }
  std::sort(finite.begin(), finite.end());
  s.min = finite.front();
  s.max = finite.back();
  s.p5 = quantile_of_sorted(finite, 0.05);
  s.p50 = quantile_of_sorted(finite, 0.50);
  s.p95 = quantile_of_sorted(finite, 0.95);
  return s;
}

double student_t_975(std::int64_t dof) {
  const boost::math::students_t_distribution<double> t(static_cast<double>(dof));
  return boost::math::quantile(boost::math::complement(t, 0.025));
}

double wilcoxon_signed_rank_p(std::span<const double> differences) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (differences.empty()) return kNaN;
  std::vector<double> d;
  for (const double x : differences) {
    if (std::isnan(x)) return kNaN;
    if (x != 0.0) d.push_back(x);
  }
  const std::size_t n = d.size();
  if (n == 0) return 1.0;
  // Ranks of |d| (1 … n), ties at their mean, doubled so that they are whole numbers.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return std::abs(d[i]) < std::abs(d[j]); });
  std::vector<std::int64_t> rank2(n);
  double tie_term = 0;  // Σ (t³ − t) over the groups of tied magnitudes
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && std::abs(d[order[j + 1]]) == std::abs(d[order[i]]))
      ++j;
    const auto doubled_mean = static_cast<std::int64_t>(i + j + 2);  // 2 · (i + j + 2) / 2
    for (std::size_t k = i; k <= j; ++k)
      rank2[order[k]] = doubled_mean;
    const auto t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  std::int64_t w2 = 0, total2 = 0;  // 2·W⁺ and 2·n(n+1)/2
  for (std::size_t i = 0; i < n; ++i) {
    total2 += rank2[i];
    if (d[i] > 0) w2 += rank2[i];
  }
  if (n <= 60) {
    // count[s]: sign patterns with 2·W⁺ = s (as doubles: up to 2⁶⁰ patterns).
    std::vector<double> count(static_cast<std::size_t>(total2) + 1, 0.0);
    count[0] = 1.0;
    std::int64_t reach = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::int64_t s = reach; s >= 0; --s)
        if (count[static_cast<std::size_t>(s)] != 0.0)
          count[static_cast<std::size_t>(s + rank2[i])] += count[static_cast<std::size_t>(s)];
      reach += rank2[i];
    }
    double below = 0, above = 0, all = 0;
    for (std::int64_t s = 0; s <= total2; ++s) {
      const double c = count[static_cast<std::size_t>(s)];
      all += c;
      if (s <= w2) below += c;
      if (s >= w2) above += c;
    }
    return std::min(1.0, 2.0 * std::min(below, above) / all);
  }
  const auto nn = static_cast<double>(n);
  const double w = 0.5 * static_cast<double>(w2);
  const double mean = nn * (nn + 1) / 4.0;
  const double variance = nn * (nn + 1) * (2 * nn + 1) / 24.0 - tie_term / 48.0;
  if (!(variance > 0)) return 1.0;
  const double z = (std::abs(w - mean) - 0.5) / std::sqrt(variance);
  return std::min(1.0, std::erfc(std::max(z, 0.0) / std::sqrt(2.0)));
}

PairedSummary paired_summary(std::span<const double> a, std::span<const double> b) {
  std::vector<double> x, y, d;
  std::vector<std::int64_t> index;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (std::isnan(a[i]) || std::isnan(b[i])) continue;
    x.push_back(a[i]);
    y.push_back(b[i]);
    d.push_back(a[i] - b[i]);
    index.push_back(static_cast<std::int64_t>(i));
  }
  PairedSummary p;
  p.pairs = static_cast<std::int64_t>(d.size());
  p.a = summarize(x, index, false);
  p.b = summarize(y, index, false);
  p.difference = summarize(d, index, true);
  p.wilcoxon_p = wilcoxon_signed_rank_p(d);
  return p;
}

}  // namespace afsmc::io
