#include "afsmc_io/csv_writer.hpp"

#include <stdexcept>

#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

static_assert(kMaxNumberChars + 1 == 33, "csv_line_max assumes 32 characters per number");

char* write_csv_line(char* out, std::span<const double> values) noexcept {
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c != 0) *out++ = ',';
    out = write_number(out, values[c]);
  }
  *out++ = '\n';
  return out;
}

void CsvWriter::header(std::span<const std::string> names) {
  line_max_ = csv_line_max(names.size());
  if (line_max_ > BufferedFile::kBufferSize)
    throw std::invalid_argument("trajectory: too many columns for one buffered line");
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c != 0) file_.write(",");
    file_.write(names[c]);
  }
  file_.write("\n");
}

}  // namespace afsmc::io
