#pragma once

#include <cstdint>

#include "afsmc/random.hpp"

namespace afsmc::io {

//! SplitMix64's increment (the golden-ratio "gamma" 0x9e3779b97f4a7c15).
inline constexpr std::uint64_t kSplitMixGamma = 0x9e3779b97f4a7c15ULL;

//! Output number k (k ≥ 1) of afsmc::SplitMix64 seeded with `seed`, in O(1): SplitMix64's state
//! after k steps is seed + k·gamma (mod 2⁶⁴), so a stream can be entered anywhere.
[[nodiscard]] constexpr std::uint64_t splitmix64_output(std::uint64_t seed,
                                                        std::uint64_t k) noexcept {
  SplitMix64 g(seed + (k - 1) * kSplitMixGamma);
  return g();
}

//! The `simulation.seed` of run i (i = 0, 1, …) of a campaign with seed S:
//!   run_seed(S, i) = splitmix64_output(S, i + 1) >> 1,
//! i.e. the (i+1)-th output of SplitMix64(S), shifted into [0, 2⁶³) (a TOML integer). Run i's
//! current realization depends on (S, i) alone: not on the thread or process that flies it, nor
//! on the order runs execute.
[[nodiscard]] constexpr std::int64_t run_seed(std::uint64_t campaign_seed,
                                              std::int64_t index) noexcept {
  return static_cast<std::int64_t>(
      splitmix64_output(campaign_seed, static_cast<std::uint64_t>(index) + 1) >> 1U);
}

//! Domain separation of the --vary streams from the run's own random processes (whose generators
//! are seeded with run_seed itself): the fractional part of √2, as in SHA-512's first word.
inline constexpr std::uint64_t kVaryStreamTag = 0x6a09e667f3bcc908ULL;

//! The seed of the stream that draws --vary argument v (v = 0, 1, … in command-line order) for
//! run i:
//!   vary_seed(S, i, v) = splitmix64_output(run_seed(S, i) XOR tag, v + 1).
//! One stream per (run, key): adding a --vary argument leaves the draws of the others unchanged.
[[nodiscard]] constexpr std::uint64_t vary_seed(std::uint64_t campaign_seed, std::int64_t index,
                                                std::int64_t vary_index) noexcept {
  return splitmix64_output(
      static_cast<std::uint64_t>(run_seed(campaign_seed, index)) ^ kVaryStreamTag,
      static_cast<std::uint64_t>(vary_index) + 1);
}

}  // namespace afsmc::io
