#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "afsmc/sim/row_sink.hpp"

namespace afsmc::io {

//! The instants at which a campaign samples every run's logged signal to draw its envelope: the
//! logging grid of the campaign's scenario, thinned to at most `max_points` instants.
struct EnvelopeGrid {
  std::vector<double> t;  //!< ascending instants [s]

  //! t_j = j·stride·log_period_s for j = 0 … ⌊(rows − 1)/stride⌋, rows = round(duration_s /
  //! log_period_s) + 1 the logged rows of one run, stride = ⌈(rows − 1)/(max_points − 1)⌉ ≥ 1.
  //! 200 s logged every 0.05 s: 4001 rows, stride 5, 801 instants 0.25 s apart.
  [[nodiscard]] static EnvelopeGrid of_run(double duration_s, double log_period_s,
                                           std::size_t max_points = 1000);
};

//! y(t) at the grid's instants by linear interpolation between the logged samples (exact where
//! an instant is a logged time); NaN outside [t.front(), t.back()] (e.g. after a run diverged).
//! `t` ascending, as long as `y`.
[[nodiscard]] std::vector<double> sample_on_grid(std::span<const double> t,
                                                 std::span<const double> y,
                                                 const EnvelopeGrid& grid);

//! sample_on_grid of some columns while a run flies (a sim::RowSink), so that no trajectory is
//! kept: each grid instant is filled as soon as the row after it is logged. The rounding slack is
//! taken from the grid's last instant (the run's duration) rather than the last logged time.
class GridSampler final : public sim::RowSink {
 public:
  //! `columns` to sample; the time column is "t".
  GridSampler(const EnvelopeGrid& grid, std::vector<std::string> columns);

  void header(std::span<const std::string> names) override;
  void row(std::span<const double> values) noexcept override;

  //! Column k's values at the grid's instants; NaN where no row covers an instant.
  [[nodiscard]] std::vector<double> samples(std::size_t k) const;

 private:
  const EnvelopeGrid* grid_;
  std::vector<std::string> names_;
  std::vector<std::size_t> index_;  // of the sampled columns in a row
  std::size_t t_index_ = 0;
  double slack_ = 0;
  std::size_t next_ = 0;  // first instant not yet filled
  bool any_ = false;      // a row has been seen
  double t_prev_ = 0;
  std::vector<double> prev_;                 // the sampled columns of the last row
  std::vector<std::vector<double>> values_;  // per column, per instant
};

//! Bands of many runs' samples at each instant of a grid.
struct EnvelopeBands {
  std::vector<double> min, p5, p50, p95, max;  //!< per instant; NaN where no run has a value
  std::vector<std::int64_t> count;             //!< runs with a (non-NaN) value at the instant
  //! Of them, those the quantiles are over (= count, unless the quantiles are of a sample).
  std::vector<std::int64_t> quantile_count;
};

//! Per instant j: min, 5 %, 50 %, 95 % quantiles (type 7, as quantile_of_sorted) and max of
//! runs[r][j] over the runs r whose value is not NaN. Each run holds `points` values.
[[nodiscard]] EnvelopeBands envelope_bands(std::span<const std::vector<double>* const> runs,
                                           std::size_t points);

}  // namespace afsmc::io
