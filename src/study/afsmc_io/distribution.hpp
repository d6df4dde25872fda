#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace afsmc::io {

//! A malformed distribution or --vary argument; what() says what is wrong and what is expected.
class DistributionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

//! A distribution of one scenario value in a Monte Carlo campaign, in the unit of the key it is
//! drawn for (`vehicle.z0_m=uniform(0,3)` draws metres).
struct Distribution {
  enum class Kind { uniform, normal, choice };
  Kind kind = Kind::uniform;
  //! uniform: {a, b} with a < b, draws in [a, b); normal: {mu, sigma} with sigma > 0;
  //! choice: the values, at least one, each drawn with equal probability.
  std::vector<double> parameters;

  //! Parses "uniform(a,b)", "normal(mu,sigma)" or "choice(v1,v2,...)" (blanks allowed around
  //! names, parentheses, commas and numbers; numbers as C++/TOML decimal floats, finite). Throws
  //! DistributionError: unknown name (with a did-you-mean), wrong argument count, a number that
  //! does not parse, b ≤ a, sigma ≤ 0, trailing text.
  [[nodiscard]] static Distribution parse(std::string_view text);

  //! One value from the stream `seed` (see campaign_seeds.hpp): uniform a + (b − a)·U with U the
  //! top 53 bits of the first Xoshiro256** output (a·(1 − U) + b·U when b − a overflows); normal mu
  //! + sigma·N with N the first value of afsmc::NormalGenerator(seed) (Marsaglia's polar method);
  //! choice values[⌊U·n⌋]. Depends on nothing but (parameters, seed): bit-identical on every
  //! thread, process and platform.
  [[nodiscard]] double draw(std::uint64_t seed) const noexcept;

  //! Values that stand for the distribution when a campaign checks its keys before any run, in
  //! order of preference: uniform: midpoint, a, b; normal: mu, mu − sigma, mu + sigma; choice:
  //! every value.
  [[nodiscard]] std::vector<double> representatives() const;

  //! `value` as the text of a --set override: shortest round-trip form; for uniform and normal
  //! always with a fraction or an exponent ("2.0", never "2"), so that an integer-only key
  //! rejects a continuous distribution instead of accepting a draw that happens to be whole.
  [[nodiscard]] std::string format(double value) const;

  //! The canonical text, e.g. "uniform(1, 2.5)".
  [[nodiscard]] std::string to_string() const;
};

//! One --vary argument: "KEY=DISTRIBUTION", e.g. "depth.k1=uniform(0.1,0.3)".
struct VaryKey {
  std::string key;  //!< dotted scenario key, as for --set
  Distribution distribution;

  //! Parses "KEY=DIST" (blanks around KEY allowed); throws DistributionError naming the argument.
  [[nodiscard]] static VaryKey parse(std::string_view assignment);

  //! The override "KEY=VALUE" that applies `value` (formatted by Distribution::format).
  [[nodiscard]] std::string assignment(double value) const;
};

//! One --grid argument of `afsmc sweep`: "KEY=a:b:n", n ≥ 1 points evenly from a to b (both
//! included; a < b when n > 1; point j is a + (b − a)·j/(n − 1), or between() when b − a
//! overflows), as a VaryKey whose distribution is the choice of those points. Throws
//! DistributionError naming the argument.
[[nodiscard]] VaryKey parse_grid_axis(std::string_view assignment);

//! a + (b − a)·t, finite for finite a, b and t in [0, 1]: a·(1 − t) + b·t when b − a overflows.
[[nodiscard]] double between(double a, double b, double t) noexcept;

//! The most points of one grid axis.
inline constexpr int kMaxGridPoints = 1000;

}  // namespace afsmc::io
