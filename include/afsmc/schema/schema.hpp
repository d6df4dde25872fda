#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace afsmc::schema {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

//! x in its shortest round-trip form ("0.01", "1e-12", "inf").
[[nodiscard]] inline std::string shortest(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return {buffer, end};
}

//! What a number accepts besides being one: an interval, and whether ±∞ may be written. NaN is
//! never accepted.
struct Bound {
  double lo = -kInf;              //!< lower end
  double hi = kInf;               //!< upper end
  bool lo_open = false;           //!< lo < x (else lo ≤ x)
  bool hi_open = false;           //!< x < hi (else x ≤ hi)
  bool infinity_allowed = false;  //!< ±∞ is a value (e.g. "no bound"); else finite only

  [[nodiscard]] bool admits(double x) const noexcept {
    if (std::isnan(x) || (!infinity_allowed && !std::isfinite(x))) return false;
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
};

inline constexpr Bound kAnyFinite{};
inline constexpr Bound kPositive{0.0, kInf, true, false, false};
inline constexpr Bound kNonNegative{0.0, kInf, false, false, false};
//! Any number, ±∞ included (bounds of a saturation, a projection).
inline constexpr Bound kExtended{-kInf, kInf, false, false, true};
//! (0, +∞]: a positive value where +∞ means "none" (a limit, an integral time).
inline constexpr Bound kPositiveOrInf{0.0, kInf, true, false, true};
[[nodiscard]] constexpr Bound in_closed(double lo, double hi) noexcept {
  return {lo, hi, false, false, false};
}
[[nodiscard]] constexpr Bound in_half_open(double lo, double hi) noexcept {  // [lo, hi)
  return {lo, hi, false, true, false};
}
[[nodiscard]] constexpr Bound in_open(double lo, double hi) noexcept {
  return {lo, hi, true, true, false};
}

//! The declaration of one key, besides its name, type and member: unit, accepted values and a
//! one-line doc. A key's default is the value its member holds in a default-built scenario.
struct Key {
  std::string_view unit;     //!< "m", "s", "deg", "deg/s", "1/s", "rad", "1" (a ratio), "" (none)
  Bound bound = kAnyFinite;  //!< numbers (and each element of a list): the accepted interval
  std::string_view doc;      //!< one line: what it means
  //! A derived default: the key path whose value this key takes when it is absent (e.g.
  //! depth.surface_u0_mps ← vehicle.u0_mps); an error in the value is then blamed on that key.
  std::string_view default_from = {};
};

//! One value of a closed set, as the scenario spells it.
struct Choice {
  std::string_view name;  //!< e.g. "gauss_markov"
  std::string_view doc;   //!< one line
};

//! A closed set of values of the enum E: choice i has the enum value values[i].
template <class E>
struct Choices {
  std::span<const E> values;
  std::span<const Choice> choices;

  [[nodiscard]] std::size_t index_of(E e) const noexcept {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (values[i] == e) return i;
    return 0;
  }
  [[nodiscard]] std::string_view name(E e) const noexcept { return choices[index_of(e)].name; }
};

//! The operations a scenario's declaration is read through: the TOML reader (which assigns the
//! values it finds and checks them), the writer (which prints them), the documentation (which
//! lists every key with its default) and the source map (which records where a key came from)
//! are Visitors. A parameter struct declares its keys once, in a free function
//! `void describe(Visitor&, Struct&)` that calls these in the order the keys are written. A
//! Visitor may change the values (the reader) or only look at them. Not a hot path.
class Visitor {
 public:
  using Body = std::function<void(Visitor&)>;

  Visitor() = default;
  Visitor(const Visitor&) = delete;
  Visitor& operator=(const Visitor&) = delete;
  virtual ~Visitor() = default;

  virtual void number(std::string_view key, double& value, const Key& meta) = 0;
  //! An integer within [lo, hi].
  virtual void integer(std::string_view key, std::int64_t& value, std::int64_t lo, std::int64_t hi,
                       const Key& meta) = 0;
  virtual void boolean(std::string_view key, bool& value, const Key& meta) = 0;
  //! Free text (valid UTF-8).
  virtual void text(std::string_view key, std::string& value, const Key& meta) = 0;
  //! One of `choices`, by index (see the typed helper `choice` below).
  virtual void choice(std::string_view key, std::size_t& index, std::span<const Choice> choices,
                      const Key& meta) = 0;
  //! A list of numbers, each within meta.bound.
  virtual void numbers(std::string_view key, std::vector<double>& values, const Key& meta) = 0;
  //! A list of pairs [a, b] (e.g. [time, value] points); a within `first`, b within meta.bound.
  virtual void pairs(std::string_view key, std::vector<std::pair<double, double>>& values,
                     const Bound& first, const Key& meta) = 0;
  //! A table of numbers keyed by name, every name one of `names`, each an `item` (e.g. "REMUS
  //! 100 coefficient"): overrides by name.
  virtual void named_numbers(std::string_view key,
                             std::vector<std::pair<std::string, double>>& values,
                             std::span<const std::string_view> names, std::string_view item,
                             const Key& meta) = 0;
  //! A sub-table `key`: its keys are declared by `body` (absent table: every key at its default).
  virtual void table(std::string_view key, std::string_view doc, const Body& body) = 0;
  //! A sub-table that may be absent, and whose presence means something (`present`): read sets
  //! it, the writer writes the table only when it is set.
  virtual void optional_table(std::string_view key, bool& present, std::string_view doc,
                              const Body& body) = 0;
  //! Keys that exist only when `active` (e.g. only for model = "constant"); `condition` says so
  //! in the documentation, which lists them whatever `active` is.
  virtual void when(bool active, std::string_view condition, const std::function<void()>& body) = 0;
  //! A constraint between keys, checked after they are read: the reader rejects the value of
  //! `key` (a key of the current table) with `message` unless `ok`.
  virtual void check(bool ok, std::string_view key, std::string_view message) = 0;
};

//! An enum key: reads/writes `value` through its index in `choices`.
template <class E>
void choice(Visitor& v, std::string_view key, E& value, const Choices<E>& choices,
            const Key& meta) {
  std::size_t index = choices.index_of(value);
  v.choice(key, index, choices.choices, meta);
  value = choices.values[index];
}

//! An int member through Visitor::integer.
inline void integer(Visitor& v, std::string_view key, int& value, int lo, int hi, const Key& meta) {
  std::int64_t wide = value;
  v.integer(key, wide, lo, hi, meta);
  value = static_cast<int>(wide);
}

}  // namespace afsmc::schema
