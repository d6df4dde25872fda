#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "afsmc/sim/row_sink.hpp"

namespace afsmc {

//! A run's logged signals kept in memory: named columns of doubles, column-major, preallocated
//! for a known number of rows so that appending a row never allocates (docs/design.md §1). Rows
//! past the capacity are refused (append_row returns false), never reallocated. The writers do
//! not need it (they stream, sim::RowSink); it is for analysis in-process: tests, benchmarks,
//! scripting. As a sink, it takes its columns when attached to a run.
class Trajectory final : public sim::RowSink {
 public:
  Trajectory() = default;
  explicit Trajectory(std::size_t capacity) : capacity_(capacity) {}
  Trajectory(std::vector<std::string> names, std::size_t capacity)
      : names_(std::move(names)), capacity_(capacity), data_(names_.size() * capacity, 0.0) {}

  //! sim::RowSink: sets the columns (and allocates the capacity for them); drops any rows.
  void header(std::span<const std::string> names) override {
    names_.assign(names.begin(), names.end());
    data_.assign(names_.size() * capacity_, 0.0);
    rows_ = 0;
  }
  void row(std::span<const double> values) noexcept override { (void)append_row(values); }

  [[nodiscard]] std::size_t columns() const noexcept { return names_.size(); }
  [[nodiscard]] std::size_t rows() const noexcept { return rows_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return names_; }

  //! Index of the column `name`; throws std::out_of_range naming it when there is none.
  [[nodiscard]] std::size_t index(std::string_view name) const {
    for (std::size_t c = 0; c < names_.size(); ++c)
      if (names_[c] == name) return c;
    throw std::out_of_range("trajectory has no column '" + std::string(name) + "'");
  }
  [[nodiscard]] bool has(std::string_view name) const noexcept {
    for (const auto& n : names_)
      if (n == name) return true;
    return false;
  }

  //! The logged values of column c (rows() of them).
  [[nodiscard]] std::span<const double> column(std::size_t c) const noexcept {
    return {data_.data() + c * capacity_, rows_};
  }
  [[nodiscard]] std::span<const double> column(std::string_view name) const {
    return column(index(name));
  }
  [[nodiscard]] double at(std::size_t row, std::size_t c) const noexcept {
    return data_[c * capacity_ + row];
  }

  //! Appends one row (values in column order, columns() of them). False when full.
  bool append_row(std::span<const double> values) noexcept {
    if (rows_ >= capacity_ || values.size() != names_.size()) return false;
    for (std::size_t c = 0; c < names_.size(); ++c)
      data_[c * capacity_ + rows_] = values[c];
    ++rows_;
    return true;
  }

 private:
  std::vector<std::string> names_;
  std::size_t capacity_ = 0;
  std::size_t rows_ = 0;
  std::vector<double> data_;
};

}  // namespace afsmc
