#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/sim/row_sink.hpp"

namespace afsmc::io {

//! A fingerprint of some columns of a run, made while it flies (a sim::RowSink): FNV-1a (64 bit)
//! over the bit patterns of their values, row after row, and the number of rows. Two runs whose
//! digests and row counts are equal logged the same values there (up to a 2⁻⁶⁴ collision) —
//! what a comparison needs to know that every controller met the same disturbance, without
//! keeping either log.
class ColumnDigest final : public sim::RowSink {
 public:
  explicit ColumnDigest(std::vector<std::string> columns) : names_(std::move(columns)) {}

  void header(std::span<const std::string> names) override {
    index_.clear();
    for (const std::string& n : names_) {
      const auto it = std::find(names.begin(), names.end(), n);
      if (it == names.end()) throw std::invalid_argument("digest: no column '" + n + "'");
      index_.push_back(static_cast<std::size_t>(it - names.begin()));
    }
  }
  void row(std::span<const double> values) noexcept override {
    for (const std::size_t i : index_) {
      auto bits = std::bit_cast<std::uint64_t>(values[i]);
      for (int b = 0; b < 8; ++b, bits >>= 8) {
        hash_ ^= bits & 0xffU;
        hash_ *= 0x100000001b3ULL;
      }
    }
    ++rows_;
  }

  [[nodiscard]] std::uint64_t hash() const noexcept { return hash_; }
  [[nodiscard]] std::int64_t rows() const noexcept { return rows_; }

 private:
  std::vector<std::string> names_;
  std::vector<std::size_t> index_;
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
  std::int64_t rows_ = 0;
};

}  // namespace afsmc::io
