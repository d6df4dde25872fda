#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace afsmc::io {

//! The most characters write_number writes ("-2.2250738585072014e-308" and a margin).
inline constexpr std::size_t kMaxNumberChars = 32;

//! Writes v in shortest round-trip form (std::to_chars; equal runs give equal bytes), "nan" for
//! NaN, into out[0, kMaxNumberChars); returns the end. The number format of trajectory.csv,
//! runs.csv and comparison.csv. Allocates nothing.
char* write_number(char* out, double v) noexcept;

//! Appends write_number's text of v.
void append_number(std::string& out, double v);

//! A JSON number in shortest round-trip form; null for NaN and ±∞ (JSON has neither).
[[nodiscard]] std::string json_number(double v);

//! A double-quoted string with ", \ and control characters escaped as JSON and TOML both read
//! them (\uXXXX); TOML also gets DEL escaped.
[[nodiscard]] std::string quoted_string(std::string_view s);

//! The pieces of `text` between the separators ("a.b" → {"a", "b"}; "" → {""}).
[[nodiscard]] std::vector<std::string> split(std::string_view text, char separator);

//! A Markdown table cell: pipes escaped, line breaks flattened.
[[nodiscard]] std::string md_cell(std::string_view text);

//! The scenario file's text. ScenarioError (key "(file)") for a file that does not exist, a
//! directory, a device or pipe, an empty file, or one over 1 MiB.
[[nodiscard]] std::string read_text_file(const std::string& path);

//! A Markdown table number: 4 significant digits, "—" where there is none.
[[nodiscard]] std::string md_number(double v);

}  // namespace afsmc::io
