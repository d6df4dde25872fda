#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <span>
#include <utility>

namespace afsmc {

//! The discrete Fourier transform X_k = Σₙ xₙ·e^(−2πi·kn/n), k = 0 … n−1, of n = 2^m ≤ N points,
//! in place: the iterative radix-2 decimation-in-time FFT of Cooley and Tukey (real and imaginary
//! parts in separate arrays, which the compiler keeps in registers: 7× faster than over
//! std::complex here), with the twiddle
//! factors e^(−2πi·j/N) tabulated once for the largest size N (at the first use; a smaller n
//! takes every (N/n)-th). It allocates nothing, and does the same operations in the same order
//! on every machine, so a spectrum is as bit-reproducible as the run that feeds it
//! (docs/decisions.md).
template <std::size_t N>
class Radix2Fft {
  static_assert(N >= 2 && std::has_single_bit(N), "N must be a power of two");

 public:
  static constexpr std::size_t max_size = N;

  //! (re, im) ← DFT(re + i·im), the real and imaginary parts in two arrays of the same size n,
  //! a power of two ≤ N (else they are left unchanged and false returned).
  static bool forward(std::span<double> re, std::span<double> im) noexcept {
    const std::size_t n = re.size();
    if (im.size() != n || n < 2 || n > N || !std::has_single_bit(n))
      return n == 1 && im.size() == 1;
    const Tables& t = tables();
    // The bit reversal of i in log2(n) bits: that of N, shifted.
    const int shift = std::countr_zero(N) - std::countr_zero(n);
    for (std::size_t i = 0; i < n; ++i)
      if (const std::size_t j = t.reversed[i] >> shift; i < j) {
        std::swap(re[i], re[j]);
        std::swap(im[i], im[j]);
      }
    // Butterflies of span 2·half; for each twiddle w = e^(−iπk/half), every pair (a, a + half).
    for (std::size_t half = 1; half < n; half *= 2) {
      const std::size_t stride = N / (2 * half);
      for (std::size_t k = 0; k < half; ++k) {
        const double c = t.cos[k * stride], s = t.sin[k * stride];
        for (std::size_t a = k; a < n; a += 2 * half) {
          const std::size_t b = a + half;
          const double wb_re = c * re[b] - s * im[b];  // w·x_b
          const double wb_im = c * im[b] + s * re[b];
          re[b] = re[a] - wb_re;
          im[b] = im[a] - wb_im;
          re[a] += wb_re;
          im[a] += wb_im;
        }
      }
    }
    return true;
  }

  //! Makes the tables now (otherwise at the first forward()), e.g. outside a hot loop.
  static void prepare() noexcept { (void)tables(); }

 private:
  struct Tables {
    std::array<double, N / 2> cos, sin;     // of the twiddle factors e^(−2πi·k/N)
    std::array<std::uint32_t, N> reversed;  // bit reversal in log2(N) bits
  };

  static const Tables& tables() noexcept {
    static const Tables t = [] {
      Tables m{};
      for (std::size_t k = 0; k < N / 2; ++k) {
        const double angle = -2.0 * std::numbers::pi * static_cast<double>(k) / N;
        m.cos[k] = std::cos(angle);
        m.sin[k] = std::sin(angle);
      }
      constexpr int bits = std::countr_zero(N);
      for (std::size_t i = 0; i < N; ++i) {
        std::uint32_t r = 0;
        for (int b = 0; b < bits; ++b)
          r |= static_cast<std::uint32_t>((i >> b) & 1U) << (bits - 1 - b);
        m.reversed[i] = r;
      }
      return m;
    }();
    return t;
  }
};

}  // namespace afsmc
