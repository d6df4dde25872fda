#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "afsmc/parameter_error.hpp"
#include "afsmc/text/did_you_mean.hpp"
#include "plants/remus100/remus100_coefficients.hpp"

namespace afsmc::plants::remus100 {

//! The field of kRemus100Fields called `name` (exact, case-sensitive), or nullptr.
[[nodiscard]] constexpr const CoefficientField* find_coefficient(std::string_view name) noexcept {
  for (const CoefficientField& field : kRemus100Fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

namespace detail {

[[noreturn]] inline void throw_unknown_coefficient(std::string_view name) {
  const std::string suggestion =
      did_you_mean(name, kRemus100Fields, [](const CoefficientField& f) { return f.name; });
  std::string message =
      "unknown REMUS 100 coefficient (the names are those of "
      "data/remus100-prestero2001.csv)";
  if (!suggestion.empty()) message += "; did you mean \"" + suggestion + "\"?";
  throw ParameterError(std::string(name), message);
}

}  // namespace detail

//! The value of the coefficient called `name`. Throws ParameterError naming an unknown key, with
//! a did-you-mean suggestion ("Zuud" → "Zuuds").
[[nodiscard]] inline double get_coefficient(const Remus100Coefficients& c, std::string_view name) {
  const CoefficientField* field = find_coefficient(name);
  if (field == nullptr) detail::throw_unknown_coefficient(name);
  return c.*(field->member);
}

//! Overrides the coefficient called `name` (a name of kRemus100Fields, in the field's SI unit).
//! Throws ParameterError naming an unknown key (with a did-you-mean suggestion) or a non-finite
//! value. Physical consistency (m > 0, M ≻ 0, …) is checked when a plant is built from `c`.
inline void set_coefficient(Remus100Coefficients& c, std::string_view name, double value) {
  const CoefficientField* field = find_coefficient(name);
  if (field == nullptr) detail::throw_unknown_coefficient(name);
  require_finite(value, name);
  c.*(field->member) = value;
}

//! Throws ParameterError unless every field is finite and the physical parameters are sensible:
//! m, W, B, ρ, g ≥ 0 with m > 0, Ixx, Iyy, Izz > 0. (That M = M_RB + M_A is positive definite is
//! checked by the plant, which inverts it.)
inline void validate(const Remus100Coefficients& c) {
  for (const CoefficientField& field : kRemus100Fields)
    require_finite(c.*(field.member), field.name);
  require_positive(c.m, "m");
  require_non_negative(c.W, "W");
  require_non_negative(c.B, "B");
  require_positive(c.rho, "rho");
  require_positive(c.g, "g");
  require_positive(c.Ixx, "Ixx");
  require_positive(c.Iyy, "Iyy");
  require_positive(c.Izz, "Izz");
}

}  // namespace afsmc::plants::remus100
