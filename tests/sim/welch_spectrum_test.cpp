// afsmc::Radix2Fft against the DFT written out, and sim::WelchSpectrum on signals whose power
// spectrum is known in closed form: a sinusoid (all its power A²/2 near f₀), white noise (a flat
// density σ²·2Ts, total σ²), a constant (nothing: each segment's mean is removed).
#include "afsmc/sim/welch_spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "afsmc/math/fft.hpp"
#include "afsmc/parameter_error.hpp"

namespace {

using afsmc::sim::SpectrumResult;
using afsmc::sim::WelchSpectrum;
using Fft = afsmc::Radix2Fft<2048>;

std::vector<std::complex<double>> dft(const std::vector<std::complex<double>>& x) {
  const std::size_t n = x.size();
  std::vector<std::complex<double>> X(n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j)
      X[k] += x[j] * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(k * j % n) /
                                         static_cast<double>(n));
  return X;
}

TEST(Radix2Fft, EqualsTheDftWrittenOutForEverySize) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  for (std::size_t n = 2; n <= 1024; n *= 2) {
    std::vector<std::complex<double>> x(n);
    for (auto& v : x)
      v = {g(rng), g(rng)};
    const auto want = dft(x);
    std::vector<double> re(n), im(n);
    for (std::size_t j = 0; j < n; ++j) {
      re[j] = x[j].real();
      im[j] = x[j].imag();
    }
    ASSERT_TRUE(Fft::forward(re, im));
    double scale = 0.0;
    for (const auto& v : want)
      scale = std::max(scale, std::abs(v));
    for (std::size_t k = 0; k < n; ++k)
      EXPECT_NEAR(std::abs(std::complex(re[k], im[k]) - want[k]), 0.0, 1e-12 * scale)
          << "n = " << n << ", k = " << k;
  }
}

TEST(Radix2Fft, RefusesSizesItCannotTransform) {
  std::vector<double> re(12, 1.0), im(12, 0.0);
  EXPECT_FALSE(Fft::forward(re, im));
  EXPECT_EQ(re[1], 1.0);  // untouched
  std::vector<double> big(4096), big_im(4096);
  EXPECT_FALSE(Fft::forward(big, big_im));
  std::vector<double> four(4), three(3);
  EXPECT_FALSE(Fft::forward(four, three));  // parts of different sizes
  std::vector<double> one{3.0}, one_im{0.0};
  EXPECT_TRUE(Fft::forward(one, one_im));  // the DFT of one point is itself
  EXPECT_EQ(one[0], 3.0);
}

// Feeds samples u(k·Ts) of a run of `n` samples; returns the spectrum.
template <class Signal>
SpectrumResult spectrum_of(Signal u, double Ts, std::int64_t n) {
  WelchSpectrum w(Ts, n);
  for (std::int64_t k = 0; k < n; ++k)
    w.update(u(k));
  return w.result();
}

TEST(WelchSpectrum, ChoosesTheSegmentFromTheRunLength) {
  // 200 s at 0.01 s: 2048 samples (20.48 s), segments at every 1024 new samples.
  const SpectrumResult r = spectrum_of([](auto) { return 0.0; }, 0.01, 20001);
  EXPECT_EQ(r.segment, 2048U);
  EXPECT_EQ(r.segments, (20001 - 2048) / 1024 + 1);
  EXPECT_DOUBLE_EQ(r.resolution(), 1.0 / 20.48);
  EXPECT_DOUBLE_EQ(r.nyquist(), 50.0);
  EXPECT_EQ(r.bins(), 1025U);
  // 200 s at 0.05 s: 4001 samples, a quarter is 1000 → 512.
  EXPECT_EQ(spectrum_of([](auto) { return 0.0; }, 0.05, 4001).segment, 512U);
  // Too short (a quarter below 16 samples): no spectrum, NaN band powers.
  const SpectrumResult none = spectrum_of([](auto) { return 1.0; }, 0.01, 63);
  EXPECT_EQ(none.segments, 0);
  EXPECT_EQ(none.bins(), 0U);
  EXPECT_TRUE(std::isnan(none.band_power(0.0, 1.0)));
  EXPECT_THROW(WelchSpectrum(0.0, 100), afsmc::ParameterError);
}

TEST(WelchSpectrum, ASinusoidPutsItsPowerAtItsFrequency) {
  const double Ts = 0.01, A = 0.2, f0 = 3.0;  // 3 Hz: 61.44 bins of 1/20.48 Hz, between bins
  const SpectrumResult r = spectrum_of(
      [&](std::int64_t k) {
        return 0.1 + A * std::sin(2.0 * std::numbers::pi * f0 * static_cast<double>(k) * Ts);
      },
      Ts, 20001);
  const double total = r.band_power(0.0, 1e9);
  EXPECT_NEAR(total, A * A / 2.0, 0.01 * A * A / 2.0);                       // Parseval
  EXPECT_NEAR(r.band_power(2.8, 3.2), total, 1e-3 * total);                  // all of it near f₀
  EXPECT_LT(r.band_power(0.0, 2.5) + r.band_power(3.5, 1e9), 1e-4 * total);  // Hann leakage
}

TEST(WelchSpectrum, WhiteNoiseHasAFlatDensityOfTwoSigmaSquaredTs) {
  const double Ts = 0.01, sigma = 0.3;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, sigma);
  const std::int64_t n = 2048 * 200;
  const SpectrumResult r = spectrum_of([&](auto) { return g(rng); }, Ts, n);
  ASSERT_EQ(r.segments, (n - 2048) / 1024 + 1);
  const double level = 2.0 * sigma * sigma * Ts;  // one-sided
  double mean = 0.0;
  for (std::size_t k = 1; k + 1 < r.bins(); ++k)
    mean += r.psd[k];
  mean /= static_cast<double>(r.bins() - 2);
  EXPECT_NEAR(mean, level, 0.01 * level);
  EXPECT_NEAR(r.band_power(0.0, 1e9), sigma * sigma, 0.01 * sigma * sigma);
  // Decade bands hold their share of the flat density.
  EXPECT_NEAR(r.band_power(1.0, 10.0) / r.band_power(0.0, 1e9), 9.0 / 50.0, 0.01);
}

TEST(WelchSpectrum, AConstantHasNoPowerAndANonFiniteSampleEndsTheAccumulation) {
  const SpectrumResult flat = spectrum_of([](auto) { return 0.25; }, 0.01, 20001);
  EXPECT_LT(flat.band_power(0.0, 1e9), 1e-28);
  WelchSpectrum w(0.01, 20001);
  for (int k = 0; k < 5000; ++k)
    w.update(std::sin(0.1 * k));
  const SpectrumResult before = w.result();
  w.update(std::nan(""));
  for (int k = 0; k < 5000; ++k)
    w.update(std::sin(0.1 * k));
  const SpectrumResult after = w.result();
  EXPECT_EQ(after.segments, before.segments);
  EXPECT_EQ(after.psd, before.psd);
  EXPECT_TRUE(std::isfinite(after.band_power(0.0, 1e9)));
}

}  // namespace
