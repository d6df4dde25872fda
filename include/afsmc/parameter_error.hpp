#pragma once

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace afsmc {

//! Thrown by every `validate()` of a parameter struct: names the offending parameter.
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string parameter, const std::string& message)
      : std::invalid_argument(parameter + ": " + message),
        parameter_(std::move(parameter)),
        message_(message) {}

  //! The parameter's name, as in the struct (e.g. "alpha1", "partition.widths[2]").
  [[nodiscard]] const std::string& parameter() const noexcept { return parameter_; }
  //! What is wrong with it (what() without the name).
  [[nodiscard]] const std::string& message() const noexcept { return message_; }

 private:
  std::string parameter_;
  std::string message_;
};

//! Re-throws `e` for the parameter `prefix.parameter` (a parameter of a nested struct).
[[noreturn]] inline void rethrow_under(const ParameterError& e, std::string_view prefix) {
  throw ParameterError(std::string(prefix) + "." + e.parameter(), e.message());
}

//! Throws ParameterError(name, message) unless `condition` holds.
inline void require(bool condition, std::string_view name, std::string_view message) {
  if (!condition) throw ParameterError(std::string(name), std::string(message));
}

//! Throws unless `value` is finite (not NaN, not ±∞).
inline void require_finite(double value, std::string_view name) {
  require(std::isfinite(value), name, "must be finite, got " + std::to_string(value));
}

//! Throws unless `value` is finite and > 0.
inline void require_positive(double value, std::string_view name) {
  require_finite(value, name);
  require(value > 0.0, name, "must be > 0, got " + std::to_string(value));
}

//! Throws unless `value` is finite and >= 0.
inline void require_non_negative(double value, std::string_view name) {
  require_finite(value, name);
  require(value >= 0.0, name, "must be >= 0, got " + std::to_string(value));
}

//! Runs f; a ParameterError from it is re-thrown for the key `prefix.parameter` (just
//! `parameter` for an empty prefix), the parameter renamed first when `renames` maps it or its
//! head ("partition.widths[2]" → "widths[2]"): core names to the keys of a configuration. A
//! renamed key starting with '=' is absolute (no prefix).
template <class F>
decltype(auto) renamed(std::string_view prefix,
                       std::initializer_list<std::pair<std::string_view, std::string_view>> renames,
                       F&& f) {
  try {
    return f();
  } catch (const ParameterError& e) {
    std::string p = e.parameter();
    for (const auto& [from, to] : renames) {
      if (p == from || (p.size() > from.size() && p.starts_with(from) &&
                        (p[from.size()] == '.' || p[from.size()] == '['))) {
        p = std::string(to) + p.substr(from.size());
        break;
      }
    }
    if (p.starts_with('=')) throw ParameterError(p.substr(1), e.message());
    throw ParameterError(prefix.empty() ? p : std::string(prefix) + "." + p, e.message());
  }
}

}  // namespace afsmc
