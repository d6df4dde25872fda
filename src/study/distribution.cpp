#include "afsmc_io/distribution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "afsmc/random.hpp"
#include "afsmc/text/did_you_mean.hpp"

namespace afsmc::io {

namespace {

constexpr std::array<std::string_view, 3> kNames{"uniform", "normal", "choice"};

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back()))
    s.remove_suffix(1);
  return s;
}

double parse_number(std::string_view text, std::string_view whole) {
  const std::string_view t = trim(text);
  double v = 0;
  // from_chars rejects a leading '+'; TOML and C++ literals allow it.
  const std::string_view digits = !t.empty() && t.front() == '+' ? t.substr(1) : t;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (t.empty() || ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(v))
    throw DistributionError(
        fmt::format("'{}': '{}' is not a finite number (e.g. 0.25, -3, 1e-3)", whole, t));
  return v;
}

}  // namespace

double between(double a, double b, double t) noexcept {
  const double width = b - a;
  // a·(1 − t) + b·t when b − a overflows (a < 0 < b, each beyond half the largest double).
  return std::isfinite(width) ? a + width * t : a * (1.0 - t) + b * t;
}

Distribution Distribution::parse(std::string_view text) {
  const std::string_view whole = trim(text);
  const auto open = whole.find('(');
  const std::string_view name = trim(whole.substr(0, open));
  Distribution d;
  if (name == "uniform") {
    d.kind = Kind::uniform;
  } else if (name == "normal") {
    d.kind = Kind::normal;
  } else if (name == "choice") {
    d.kind = Kind::choice;
  } else {
    const std::string hint = did_you_mean(name, kNames);
    throw DistributionError(
        fmt::format("'{}': unknown distribution '{}'{}; expected uniform(a,b), normal(mu,sigma) or "
                    "choice(v1,v2,...)",
                    whole, name, hint.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", hint)));
  }
  if (open == std::string_view::npos || whole.back() != ')')
    throw DistributionError(
        fmt::format("'{}': expected {}(...) with the numbers in parentheses", whole, name));
  const std::string_view inside = whole.substr(open + 1, whole.size() - open - 2);
  if (inside.find_first_of("()") != std::string_view::npos)
    throw DistributionError(fmt::format("'{}': unbalanced parentheses", whole));
  if (!trim(inside).empty()) {
    for (std::size_t start = 0;;) {
      const auto comma = inside.find(',', start);
      d.parameters.push_back(parse_number(inside.substr(start, comma - start), whole));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
  }
  const std::size_t n = d.parameters.size();
  switch (d.kind) {
    case Kind::uniform:
      if (n != 2)
        throw DistributionError(
            fmt::format("'{}': uniform takes 2 numbers (a, b), got {}", whole, n));
      if (!(d.parameters[0] < d.parameters[1]))
        throw DistributionError(fmt::format("'{}': uniform(a, b) needs a < b, got a = {}, b = {}",
                                            whole, d.parameters[0], d.parameters[1]));
      break;
    case Kind::normal:
      if (n != 2)
        throw DistributionError(
            fmt::format("'{}': normal takes 2 numbers (mu, sigma), got {}", whole, n));
      if (!(d.parameters[1] > 0.0))
        throw DistributionError(
            fmt::format("'{}': normal(mu, sigma) needs sigma > 0, got {}", whole, d.parameters[1]));
      break;
    case Kind::choice:
      if (n == 0)
        throw DistributionError(fmt::format("'{}': choice takes at least one number", whole));
      break;
  }
  return d;
}

double Distribution::draw(std::uint64_t seed) const noexcept {
  switch (kind) {
    case Kind::uniform: {
      Xoshiro256ss rng(seed);
      const double u = uniform01(rng);
      const double a = parameters[0], b = parameters[1];
      // a + (b − a)·u can round up to b for u close to 1: keep the draw in [a, b).
      const double v = between(a, b, u);
      return v < b ? v : std::nextafter(b, a);
    }
    case Kind::normal: {
      NormalGenerator normal(seed);
      return parameters[0] + parameters[1] * normal();
    }
    case Kind::choice: {
      Xoshiro256ss rng(seed);
      const auto n = parameters.size();
      const auto i = static_cast<std::size_t>(uniform01(rng) * static_cast<double>(n));
      return parameters[i < n ? i : n - 1];
    }
  }
  return std::nan("");
}

std::vector<double> Distribution::representatives() const {
  switch (kind) {
    case Kind::uniform:
      return {std::isfinite(parameters[0] + parameters[1])
                  ? 0.5 * (parameters[0] + parameters[1])
                  : 0.5 * parameters[0] + 0.5 * parameters[1],
              parameters[0], parameters[1]};
    case Kind::normal:
      return {parameters[0], parameters[0] - parameters[1], parameters[0] + parameters[1]};
    case Kind::choice:
      return parameters;
  }
  return {};
}

std::string Distribution::format(double value) const {
  std::string s = fmt::format("{}", value);
  if (kind != Kind::choice && s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string Distribution::to_string() const {
  std::string s = std::string(kNames[static_cast<std::size_t>(kind)]) + "(";
  for (std::size_t i = 0; i < parameters.size(); ++i)
    s += fmt::format("{}{}", i ? ", " : "", parameters[i]);
  return s + ")";
}

VaryKey VaryKey::parse(std::string_view assignment) {
  const auto eq = assignment.find('=');
  const std::string_view key = trim(assignment.substr(0, eq));
  if (eq == std::string_view::npos || key.empty())
    throw DistributionError(fmt::format(
        "--vary {}: expected KEY=DISTRIBUTION, e.g. depth.k1=uniform(0.1,0.3)", assignment));
  try {
    return {std::string(key), Distribution::parse(assignment.substr(eq + 1))};
  } catch (const DistributionError& e) {
    throw DistributionError(fmt::format("--vary {}: {}", assignment, e.what()));
  }
}

std::string VaryKey::assignment(double value) const {
  return key + "=" + distribution.format(value);
}

VaryKey parse_grid_axis(std::string_view assignment) {
  const auto eq = assignment.find('=');
  const std::string_view key = trim(assignment.substr(0, eq));
  const std::string whole(assignment);
  if (eq == std::string_view::npos || key.empty())
    throw DistributionError(fmt::format("--grid '{}': expected KEY=a:b:n", whole));
  const std::string_view spec = trim(assignment.substr(eq + 1));
  const auto c1 = spec.find(':');
  const auto c2 = c1 == std::string_view::npos ? c1 : spec.find(':', c1 + 1);
  if (c2 == std::string_view::npos || spec.find(':', c2 + 1) != std::string_view::npos)
    throw DistributionError(
        fmt::format("--grid '{}': expected KEY=a:b:n (from a to b in n points)", whole));
  const double a = parse_number(spec.substr(0, c1), whole);
  const double b = parse_number(spec.substr(c1 + 1, c2 - c1 - 1), whole);
  const double n_value = parse_number(spec.substr(c2 + 1), whole);
  if (!(n_value >= 1.0 && n_value <= kMaxGridPoints && std::floor(n_value) == n_value))
    throw DistributionError(fmt::format("--grid '{}': n must be a whole number in [1, {}], got {}",
                                        whole, kMaxGridPoints, n_value));
  const int n = static_cast<int>(n_value);
  if (n > 1 && !(a < b))
    throw DistributionError(
        fmt::format("--grid '{}': needs a < b for n > 1, got a = {}, b = {}", whole, a, b));
  Distribution d;
  d.kind = Distribution::Kind::choice;
  const double width = b - a;
  for (int j = 0; j < n; ++j) {
    double v = j == n - 1 && n > 1    ? b
               : std::isfinite(width) ? a + width * j / std::max(1, n - 1)
                                      : between(a, b, static_cast<double>(j) / std::max(1, n - 1));
    // A point that is zero up to rounding (−0.1 + 0.3/3) is zero.
    if (std::abs(v) <= 1e-12 * std::max(std::abs(a), std::abs(b))) v = 0.0;
    d.parameters.push_back(v);
  }
  return {std::string(key), std::move(d)};
}

}  // namespace afsmc::io
