#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace afsmc {

//! A run's logged signals: named columns of doubles, column-major, preallocated for a known
//! number of rows so that appending a row never allocates (docs/design.md §1). Columns are fixed at
//! construction; rows past the capacity are refused (append_row returns false), never reallocated.
class Trajectory {
 public:
  Trajectory() = default;
  Trajectory(std::vector<std::string> names, std::size_t capacity)
      : names_(std::move(names)), capacity_(capacity), data_(names_.size() * capacity, 0.0) {}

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
