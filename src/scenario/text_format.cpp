#include "afsmc_io/text_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "afsmc_io/scenario_file.hpp"

namespace afsmc::io {

char* write_number(char* out, double v) noexcept {
  if (std::isnan(v)) return std::copy_n("nan", 3, out);
  return std::to_chars(out, out + kMaxNumberChars, v).ptr;  // shortest round-trip
}

void append_number(std::string& out, double v) {
  char buffer[kMaxNumberChars];
  out.append(buffer, write_number(buffer, v));
}

std::string json_number(double v) {
  return std::isfinite(v) ? fmt::format("{}", v) : std::string("null");
}

std::string quoted_string(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04X}", c);
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> out;
  for (std::size_t start = 0;;) {
    const auto at = text.find(separator, start);
    out.emplace_back(text.substr(start, at - start));
    if (at == std::string_view::npos) return out;
    start = at + 1;
  }
}

std::string md_cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string read_text_file(const std::string& path) {
  namespace fs = std::filesystem;
  constexpr std::uintmax_t kMaxBytes = 1u << 20;  // 1 MiB: a scenario is a few kB
  const auto reject = [&](const std::string& why) {
    throw ScenarioError(path, 0, 0, "(file)", why);
  };
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) reject("cannot open the scenario file (no such file)");
  if (fs::is_directory(st)) reject("is a directory, not a scenario file");
  if (!fs::is_regular_file(st)) reject("is not a regular file (a device or a pipe?)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) reject("cannot open the scenario file");
  if (size == 0) reject("the scenario file is empty");
  if (size > kMaxBytes)
    reject(fmt::format("the scenario file has {} bytes; at most {}", size, kMaxBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) reject("cannot open the scenario file");
  // Read what is there, in chunks, never more than the cap + 1 (the file may grow meanwhile).
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  char chunk[16384];
  while (text.size() <= kMaxBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxBytes) reject("the scenario file grew beyond 1 MiB while it was read");
  return text;
}

std::string md_number(double v) {
  return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("—");
}

}  // namespace afsmc::io
