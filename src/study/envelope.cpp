#include "afsmc_io/envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "afsmc_io/sample_statistics.hpp"

namespace afsmc::io {

EnvelopeGrid EnvelopeGrid::of_run(double duration_s, double log_period_s, std::size_t max_points) {
  EnvelopeGrid g;
  if (!(duration_s >= 0.0) || !(log_period_s > 0.0) || max_points < 2) return g;
  const auto intervals = static_cast<std::size_t>(std::llround(duration_s / log_period_s));
  const std::size_t stride =
      std::max<std::size_t>(1, (intervals + max_points - 2) / (max_points - 1));
  for (std::size_t j = 0; j * stride <= intervals; ++j)
    g.t.push_back(static_cast<double>(j * stride) * log_period_s);
  return g;
}

std::vector<double> sample_on_grid(std::span<const double> t, std::span<const double> y,
                                   const EnvelopeGrid& grid) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> out(grid.t.size(), kNaN);
  const std::size_t n = std::min(t.size(), y.size());
  if (n == 0) return out;
  // Logged times and grid instants are both products k·period: allow their rounding difference.
  const double slack = 1e-9 * std::max(1.0, std::abs(t[n - 1]));
  std::size_t i = 0;
  for (std::size_t j = 0; j < grid.t.size(); ++j) {
    const double tj = grid.t[j];
    if (tj < t[0] - slack || tj > t[n - 1] + slack) continue;
    while (i + 1 < n && t[i + 1] <= tj + slack)
      ++i;
    if (i + 1 >= n || std::abs(tj - t[i]) <= slack) {
      out[j] = y[i];
      continue;
    }
    const double w = (tj - t[i]) / (t[i + 1] - t[i]);
    out[j] = y[i] + w * (y[i + 1] - y[i]);
  }
  return out;
}

GridSampler::GridSampler(const EnvelopeGrid& grid, std::vector<std::string> columns)
    : grid_(&grid),
      names_(std::move(columns)),
      slack_(1e-9 * std::max(1.0, grid.t.empty() ? 0.0 : std::abs(grid.t.back()))),
      prev_(names_.size(), 0.0),
      values_(names_.size(),
              std::vector<double>(grid.t.size(), std::numeric_limits<double>::quiet_NaN())) {}

void GridSampler::header(std::span<const std::string> names) {
  const auto index = [&](const std::string& name) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw std::invalid_argument("envelope: no column '" + name + "'");
    return static_cast<std::size_t>(it - names.begin());
  };
  t_index_ = index("t");
  index_.clear();
  for (const std::string& n : names_)
    index_.push_back(index(n));
}

void GridSampler::row(std::span<const double> values) noexcept {
  const double t = values[t_index_];
  const std::vector<double>& g = grid_->t;
  // Instants before this row (beyond the slack) lie between the previous row and this one.
  for (; next_ < g.size() && g[next_] + slack_ < t; ++next_) {
    if (!any_) continue;  // before the first row: no value
    const double tj = g[next_];
    const double w = std::abs(tj - t_prev_) <= slack_ ? 0.0 : (tj - t_prev_) / (t - t_prev_);
    for (std::size_t k = 0; k < index_.size(); ++k)
      values_[k][next_] = w == 0.0 ? prev_[k] : prev_[k] + w * (values[index_[k]] - prev_[k]);
  }
  any_ = true;
  t_prev_ = t;
  for (std::size_t k = 0; k < index_.size(); ++k)
    prev_[k] = values[index_[k]];
}

std::vector<double> GridSampler::samples(std::size_t k) const {
  std::vector<double> out = values_.at(k);
  if (!any_) return out;
  // Instants from the last row on: its value within the slack, none after.
  const std::vector<double>& g = grid_->t;
  for (std::size_t j = next_; j < g.size() && g[j] <= t_prev_ + slack_; ++j)
    out[j] = prev_[k];
  return out;
}

EnvelopeBands envelope_bands(std::span<const std::vector<double>* const> runs, std::size_t points) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  EnvelopeBands b;
  for (auto* v : {&b.min, &b.p5, &b.p50, &b.p95, &b.max})
    v->assign(points, kNaN);
  b.count.assign(points, 0);
  std::vector<double> column;
  column.reserve(runs.size());
  for (std::size_t j = 0; j < points; ++j) {
    column.clear();
    for (const std::vector<double>* run : runs)
      if (j < run->size() && !std::isnan((*run)[j])) column.push_back((*run)[j]);
    b.count[j] = static_cast<std::int64_t>(column.size());
    if (column.empty()) continue;
    std::sort(column.begin(), column.end());
    b.min[j] = column.front();
    b.max[j] = column.back();
    b.p5[j] = quantile_of_sorted(column, 0.05);
    b.p50[j] = quantile_of_sorted(column, 0.50);
    b.p95[j] = quantile_of_sorted(column, 0.95);
  }
  b.quantile_count = b.count;
  return b;
}

}  // namespace afsmc::io
