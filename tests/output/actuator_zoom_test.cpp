// The zoom of the actuator figures is drawn from the control-rate samples (actuator_window.csv):
// on the paper's disturbed case it shows the stern planes' chattering at the frequency their
// spectrum peaks at, where the logged samples (every 50 ms) alias it below 10 Hz.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "afsmc_io/run_outputs.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace {

namespace fs = std::filesystem;

// The frequency [Hz] at which the Hann-windowed DFT of x (sampled every dt) peaks, searched on a
// grid of `step` Hz from `step` to the Nyquist frequency.
double peak_frequency(std::span<const double> x, double dt, double step = 0.05) {
  double mean = 0.0;
  for (double v : x)
    mean += v / static_cast<double>(x.size());
  double best = 0.0, best_f = 0.0;
  const auto n = static_cast<double>(x.size());
  for (double f = step; f <= 0.5 / dt; f += step) {
    std::complex<double> sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double j = static_cast<double>(i);
      const double hann = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * j / (n - 1.0));
      sum += hann * (x[i] - mean) * std::polar(1.0, -2.0 * std::numbers::pi * f * j * dt);
    }
    if (std::norm(sum) > best) best = std::norm(sum), best_f = f;
  }
  return best_f;
}

TEST(ActuatorZoom, ShowsThePaperCasesChatteringAtTheFrequencyOfItsSpectrum) {
  const fs::path file = fs::path(AFSMC_SOURCE_DIR) / "scenarios" / "paper-disturbed.toml";
  auto run = afsmc::io::prepare_run(file, {});
  (void)run->record();
  run->run();
  ASSERT_EQ(run->status().code, afsmc::sim::RunStatus::Code::finished);
  const double Ts = 0.01, logged = 0.05;  // the scenario's control and log periods
  const afsmc::sim::ActuatorWindowResult w = run->actuator_window(0);  // the stern planes
  ASSERT_EQ(w.size(), afsmc::sim::ActuatorWindowResult::capacity);
  EXPECT_NEAR(w.t[1] - w.t[0], Ts, 1e-9);
  EXPECT_NEAR(w.t[w.size() - 1], 200.0, 1e-9);  // the run's last periods: its steady state
  EXPECT_TRUE(w.follows_command());             // ideal fins without delay: the command held

  // The spectrum over the whole run peaks in the chattering band (≈ 32 Hz).
  const afsmc::sim::SpectrumResult p = run->spectrum(0);
  std::size_t top = 1;
  for (std::size_t k = 1; k < p.bins(); ++k)
    if (p.psd[k] > p.psd[top]) top = k;
  const double spectrum_peak = p.frequency(top);
  ASSERT_GT(spectrum_peak, 20.0);
  // The zoom's samples show it there, within the DFT resolution of a 1 s window.
  const double zoom_peak = peak_frequency({w.actual.data(), w.size()}, Ts);
  EXPECT_NEAR(zoom_peak, spectrum_peak, 2.5) << "zoom " << zoom_peak;
  // The logged samples of the same second cannot: they alias it below their Nyquist frequency.
  const auto t = run->trajectory().column("t");
  const auto delta = run->trajectory().column("delta_s");
  std::vector<double> last;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 199.0 - 1e-9) last.push_back(delta[i]);
  ASSERT_EQ(last.size(), 21U);
  EXPECT_LE(peak_frequency(last, logged), 0.5 / logged);
  EXPECT_GT(std::abs(peak_frequency(last, logged) - spectrum_peak), 10.0);

  // actuator_window.csv holds the same samples, every channel's.
  const std::string csv = afsmc::io::actuator_window_csv(*run);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_delta_s,delta_s,delta_s_cmd,t_delta_r,delta_r,delta_r_cmd");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'),
            static_cast<std::ptrdiff_t>(afsmc::sim::ActuatorWindowResult::capacity + 1));
}

}  // namespace
