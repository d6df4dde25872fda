#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

#include "afsmc/sim/row_sink.hpp"
#include "afsmc_io/buffered_file.hpp"

namespace afsmc::io {

//! The most characters write_csv_line writes for `columns` numbers.
[[nodiscard]] constexpr std::size_t csv_line_max(std::size_t columns) noexcept {
  return columns * 33 + 1;  // kMaxNumberChars and a comma each, and the line break
}

//! Formats `values` as one CSV line (comma-separated write_number, then '\n') at `out`, which
//! must hold csv_line_max(values.size()) characters; returns the end. Allocates nothing.
char* write_csv_line(char* out, std::span<const double> values) noexcept;

//! Writes a run's rows as CSV while it flies (a sim::RowSink): the header, then one line per row,
//! numbers in shortest round-trip form (write_number), through a BufferedFile — memory does not
//! grow with the run, and row() neither allocates nor throws. finish() throws naming the file if
//! any write failed (the rows after a failed write are dropped).
class CsvWriter final : public sim::RowSink {
 public:
  //! Creates (or truncates) `file`; std::runtime_error naming it when it cannot be opened.
  explicit CsvWriter(std::filesystem::path file) : file_(std::move(file)) {}

  void header(std::span<const std::string> names) override;
  void row(std::span<const double> values) noexcept override {
    file_.commit(write_csv_line(file_.reserve(line_max_), values));
  }
  void finish() { file_.finish(); }
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_.file(); }

 private:
  BufferedFile file_;
  std::size_t line_max_ = 0;
};

}  // namespace afsmc::io
