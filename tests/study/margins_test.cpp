// Stability margins: the margins of a sampled L(jω) against closed forms, the multisine's
// measurement of a known linear system, the loop break, and the prediction a measured delay
// margin makes about the full nonlinear simulation.
#include "afsmc_io/margins.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "afsmc/math/multisine.hpp"
#include "afsmc/sim/loop_break.hpp"
#include "afsmc/sim/stability_margins.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace {

using afsmc::Multisine;
using afsmc::sim::stability_margins;
using cplx = std::complex<double>;
constexpr double kPi = std::numbers::pi;

std::vector<double> values(std::span<const double> s) {
  return {s.begin(), s.end()};
}

std::filesystem::path shipped(const char* name) {
  return std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / name;
}

// L(jω) of `loop` on 4000 log-spaced frequencies from 0.01 to 100 rad/s.
template <class Loop>
void sampled(Loop loop, std::vector<double>& omega, std::vector<cplx>& L) {
  for (int i = 0; i < 4000; ++i) {
    const double w = 0.01 * std::pow(10.0, 4.0 * i / 3999.0);
    omega.push_back(w);
    L.push_back(loop(cplx(0.0, w)));
  }
}

// L(s) = K·e^(−sτ)/(s(s + 1)): |L(jω_c)| = 1 at K = ω_c·√(ω_c² + 1), PM = 90° − atan ω_c − ω_c·τ;
// the phase crossover ω_p solves atan ω_p + ω_p·τ = 90°.
TEST(StabilityMargins, MatchTheClosedFormsOfADelayedIntegrator) {
  const double K = 2.0, tau = 0.1;
  std::vector<double> omega;
  std::vector<cplx> L;
  sampled([&](cplx s) { return K * std::exp(-s * tau) / (s * (s + 1.0)); }, omega, L);
  const auto m = stability_margins(omega, L);
  // ω_c: ω⁴ + ω² − K² = 0.
  const double wc = std::sqrt((-1.0 + std::sqrt(1.0 + 4.0 * K * K)) / 2.0);
  const double pm = 90.0 - std::atan(wc) * 180.0 / kPi - wc * tau * 180.0 / kPi;
  EXPECT_NEAR(m.crossover, wc, 1e-4 * wc);
  EXPECT_NEAR(m.phase_margin_deg, pm, 1e-3);
  EXPECT_NEAR(m.delay_margin_s, pm * kPi / 180.0 / wc, 1e-5);
  double lo = 0.1, hi = 20.0;  // bisection for ω_p
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::atan(mid) + mid * tau < kPi / 2 ? lo : hi) = mid;
  }
  const double wp = lo, gm = -20.0 * std::log10(K / (wp * std::sqrt(wp * wp + 1.0)));
  EXPECT_NEAR(m.gain_margin_at, wp, 1e-4 * wp);
  EXPECT_NEAR(m.gain_margin_db, gm, 1e-3);
  EXPECT_FALSE(std::isfinite(m.gain_reduction_db));  // no crossover where |L| > 1
  // |S| peaks where L comes closest to −1.
  double closest = 1e9;
  for (const cplx& l : L)
    closest = std::min(closest, std::abs(1.0 + l));
  EXPECT_DOUBLE_EQ(m.peak_sensitivity, 1.0 / closest);
}

// A conditionally stable loop, L(s) = (s + 1)²/s³: its phase −270° + 2·atan ω crosses −180° at
// ω = 1 where |L| = 2, so the gain may fall by 6.02 dB and rise without bound.
TEST(StabilityMargins, NameTheGainReductionOfAConditionallyStableLoop) {
  std::vector<double> omega;
  std::vector<cplx> L;
  sampled([](cplx s) { return (s + 1.0) * (s + 1.0) / (s * s * s); }, omega, L);
  const auto m = stability_margins(omega, L);
  EXPECT_NEAR(m.gain_reduction_db, -20.0 * std::log10(2.0), 1e-3);
  EXPECT_NEAR(m.gain_reduction_at, 1.0, 1e-3);
  EXPECT_FALSE(std::isfinite(m.gain_margin_db));
  EXPECT_GT(m.phase_margin_deg, 0.0);  // |L| = 1 where the phase has risen above −180°
  EXPECT_THROW((void)stability_margins(std::vector<double>{1.0}, std::vector<cplx>{1.0}),
               std::invalid_argument);
  EXPECT_THROW((void)stability_margins(std::vector<double>{2.0, 1.0}, std::vector<cplx>{1.0, 1.0}),
               std::invalid_argument);
}

// A multisine through y_k = a·y_{k−1} + b·d_{k−1} in steady state: at every excited bin the DFT
// ratio is H(e^{jωTs}) = b·e^{−jωTs}/(1 − a·e^{−jωTs}) to rounding.
TEST(Multisine, MeasuresALinearSystemAtEveryBin) {
  const std::int64_t N = 1000;
  const Multisine ms = Multisine::log_spaced(N, 30, 0.3);
  ASSERT_GE(ms.bins.size(), 20U);
  EXPECT_EQ(ms.bins.front(), 2);
  EXPECT_LT(ms.bins.back(), N / 2);
  const double a = 0.9, b = 0.5;
  std::vector<double> d(3 * N), y(3 * N, 0.0);
  double power = 0.0;
  for (std::int64_t k = 0; k < 3 * N; ++k) {
    d[k] = ms.value(k);
    if (k >= 2 * N) power += d[k] * d[k];
    if (k > 0) y[k] = a * y[k - 1] + b * d[k - 1];
  }
  EXPECT_NEAR(std::sqrt(power / N), 0.3, 1e-12);  // its RMS as asked
  const std::vector<double> dw(d.end() - N, d.end()), yw(y.end() - N, y.end());
  const auto D = afsmc::dft_at(dw, ms.bins), Y = afsmc::dft_at(yw, ms.bins);
  for (std::size_t i = 0; i < ms.bins.size(); ++i) {
    const cplx z = std::polar(1.0, -2.0 * kPi * static_cast<double>(ms.bins[i]) / N);
    const cplx H = b * z / (1.0 - a * z);
    EXPECT_NEAR(std::abs(Y[i] / D[i] - H), 0.0, 1e-6 * std::abs(H)) << ms.bins[i];
  }
  EXPECT_THROW((void)Multisine::log_spaced(4, 10, 1.0), std::invalid_argument);
  EXPECT_THROW((void)Multisine::log_spaced(100, 10, 0.0), std::invalid_argument);
}

// The break adds exactly the injection and records both sides; a zero injection flies the run
// that has no break, value for value.
TEST(LoopBreak, AddsTheInjectionAndChangesNothingElse) {
  const auto file = shipped("cart-pole-flight-ready.toml");
  const std::vector<std::string> sets{"simulation.duration_s=2"};
  auto closed = afsmc::io::prepare_run(file, sets), zero = afsmc::io::prepare_run(file, sets),
       kicked = afsmc::io::prepare_run(file, sets);
  const auto n = static_cast<std::size_t>(closed->control_steps() + 1);
  afsmc::sim::LoopBreak b;
  b.injected.assign(n, 0.0);
  zero->break_loop(b);
  for (std::size_t k = 0; k < n; ++k)
    b.injected[k] = 0.1 * std::sin(0.05 * static_cast<double>(k));
  kicked->break_loop(b);
  const auto &a = closed->record(), &z = zero->record(), &x = kicked->record();
  closed->run();
  zero->run();
  kicked->run();
  EXPECT_EQ(closed->loop_break(), nullptr);
  ASSERT_EQ(a.rows(), z.rows());
  for (std::size_t c = 0; c < a.columns(); ++c)
    EXPECT_EQ(values(a.column(c)), values(z.column(c))) << closed->columns()[c];
  const afsmc::sim::LoopBreak& r = *kicked->loop_break();
  for (std::size_t k = 0; k < n; ++k)
    EXPECT_EQ(r.applied[k], r.computed[k] + r.injected[k]) << k;
  EXPECT_NE(values(x.column("x")), values(a.column("x")));  // the injection reached the plant
  afsmc::sim::LoopBreak wrong;
  wrong.injected.assign(n - 1, 0.0);
  auto fresh = afsmc::io::prepare_run(file, sets);
  EXPECT_THROW(fresh->break_loop(wrong), std::invalid_argument);
  wrong.injected.assign(n, 0.0);
  wrong.channel = 1;
  EXPECT_THROW(fresh->break_loop(wrong), std::invalid_argument);
}

// The prediction: the delay margin measured about the cart–pole's hold (its flight-ready loop
// already delays one period) says how much more computation delay the loop takes. Half of it
// more: the run holds; one and a half times it more: the pole falls or the cart is not held.
TEST(Margins, AMeasuredDelayMarginPredictsWhereTheFullSimulationBreaks) {
#ifdef AFSMC_SANITIZED_BUILD
  GTEST_SKIP() << "four 230 s flights at 1 kHz that check numbers: Release builds only";
#endif
  afsmc::io::MarginsOptions o;
  o.scenario_file = shipped("cart-pole-flight-ready.toml");
  o.amplitude = 0.002;
  const afsmc::io::MarginsResult m = afsmc::io::measure_margins(o);
  ASSERT_EQ(m.channels.size(), 1U);
  const afsmc::io::ChannelLoop& cart = m.channels.front();
  EXPECT_TRUE(cart.linear()) << cart.distortion;
  EXPECT_LT(cart.distortion, 0.02);
  const double dm = cart.margins.delay_margin_s;
  ASSERT_GT(dm, 0.01);
  ASSERT_LT(dm, 0.08);
  EXPECT_GT(cart.margins.phase_margin_deg, 10.0);
  EXPECT_GT(cart.margins.gain_margin_db, 3.0);
  const auto fly = [&](double extra) {
    const double delay = 0.001 * std::round((0.01 + extra) / 0.001);  // whole plant steps
    auto run = afsmc::io::prepare_run(o.scenario_file,
                                      {"simulation.computation_delay_s=" + std::to_string(delay)});
    run->run();
    return run->status().code == afsmc::sim::RunStatus::Code::finished &&
           run->acceptance().passed();
  };
  EXPECT_TRUE(fly(0.5 * dm)) << "delay margin " << dm << " s";
  EXPECT_FALSE(fly(1.5 * dm)) << "delay margin " << dm << " s";
}

TEST(Margins, BadOptionsAndAnUnboundedActuatorAreRefused) {
  afsmc::io::MarginsOptions o;
  o.scenario_file = shipped("cart-pole-flight-ready.toml");
  o.record_s = 0.05;  // 5 periods
  EXPECT_THROW((void)afsmc::io::measure_margins(o), afsmc::io::MarginsError);
  o.record_s = 100.0;
  o.amplitude = 0.0;
  EXPECT_THROW((void)afsmc::io::measure_margins(o), afsmc::io::MarginsError);
  o.amplitude = 0.01;
  o.frequencies = 1;
  EXPECT_THROW((void)afsmc::io::measure_margins(o), afsmc::io::MarginsError);
}

}  // namespace
