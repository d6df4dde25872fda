#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <string_view>

namespace afsmc {

//! Levenshtein distance between `a` and `b`, letters compared case-insensitively (so "xuu" is at
//! distance 0 from "Xuu" and is suggested, though names are matched exactly). Names are short:
//! longer inputs are compared on their first 63 characters. Allocates nothing.
[[nodiscard]] inline std::size_t edit_distance(std::string_view a, std::string_view b) noexcept {
  constexpr std::size_t kMax = 63;
  a = a.substr(0, std::min(a.size(), kMax));
  b = b.substr(0, std::min(b.size(), kMax));
  const auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  std::array<std::size_t, kMax + 1> previous{};
  std::array<std::size_t, kMax + 1> current{};
  for (std::size_t j = 0; j <= b.size(); ++j)
    previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution =
          previous[j - 1] + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    previous = current;
  }
  return previous[b.size()];
}

//! The candidate closest to `name` if it is plausibly a typo of it (at most 2 edits, or a third
//! of the name's length), else the one candidate that `name` begins (at least 3 letters), else
//! "". `candidates` is any range of things convertible to
//! std::string_view; `project` maps an element to its name.
template <typename Range, typename Project>
[[nodiscard]] std::string did_you_mean(std::string_view name, const Range& candidates,
                                       Project project) {
  std::string_view best;
  std::size_t best_distance = std::string_view::npos;
  for (const auto& candidate : candidates) {
    const std::string_view c = project(candidate);
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  const std::size_t allowed = std::max<std::size_t>(2, name.size() / 3);
  if (best_distance <= allowed) return std::string(best);
  // A name that is the start of exactly one candidate ("shaped" for "shaped_step").
  std::string_view prefixed;
  int matches = 0;
  if (name.size() >= 3) {
    for (const auto& candidate : candidates) {
      const std::string_view c = project(candidate);
      if (c.size() > name.size() && edit_distance(c.substr(0, name.size()), name) == 0) {
        prefixed = c;
        ++matches;
      }
    }
  }
  return matches == 1 ? std::string(prefixed) : std::string();
}

template <typename Range>
[[nodiscard]] std::string did_you_mean(std::string_view name, const Range& candidates) {
  return did_you_mean(name, candidates, [](const auto& c) { return std::string_view(c); });
}

}  // namespace afsmc
