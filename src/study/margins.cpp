#include "afsmc_io/margins.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include "afsmc/math/multisine.hpp"
#include "afsmc/sim/loop_break.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// a − b over the N samples from `first` (the record) of two recorded commands.
std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b,
                               std::int64_t first, std::int64_t N) {
  std::vector<double> d(static_cast<std::size_t>(N));
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = a[static_cast<std::size_t>(first) + i] - b[static_cast<std::size_t>(first) + i];
  return d;
}

// A margin for the table: "none" where the grid has no crossover that defines it.
std::string md_margin(double v, double at, const char* unit) {
  if (!std::isfinite(v)) return "none";
  return fmt::format("{}{} at {} rad/s", md_number(v), unit, md_number(at));
}

}  // namespace

MarginsResult measure_margins(const MarginsOptions& o) {
  if (!(o.record_s > 0) || !std::isfinite(o.record_s))
    throw MarginsError(
        fmt::format("--record-s {}: must be a positive number of seconds", o.record_s));
  if (o.frequencies < 2 || o.frequencies > 200)
    throw MarginsError(fmt::format("--frequencies {}: must be from 2 to 200", o.frequencies));
  if (!(o.amplitude > 0) || !(o.amplitude <= 0.5))
    throw MarginsError(fmt::format(
        "--amplitude {}: must be above 0 and at most 0.5 (of the actuator's limit)", o.amplitude));
  const ReadScenario read = read_scenario_file(o.scenario_file, o.sets);
  const sim::SimulationConfig& sim = read.scenario.simulation;
  const double Ts = sim.control_period_s;
  const auto N = static_cast<std::int64_t>(std::llround(o.record_s / Ts));
  if (N < 16)
    throw MarginsError(fmt::format("--record-s {}: must be at least 16 control periods ({} s)",
                                   o.record_s, 16 * Ts));
  const auto K0 = static_cast<std::int64_t>(std::llround(sim.duration_s / Ts));
  const std::int64_t K = K0 + 2 * N;  // the last applied sample is K − 1
  std::vector<std::string> sets = o.sets;
  sets.push_back(fmt::format("simulation.duration_s={}", static_cast<double>(K) * Ts));
  const ReadScenario extended = read_scenario_file(o.scenario_file, sets);

  // Run 0 closed (a zero injection: its commands recorded the same way), run c + 1 broken at c.
  std::vector<std::unique_ptr<sim::Run>> runs;
  runs.push_back(assemble(extended));
  const std::size_t C = runs.front()->channel_count();
  const Multisine excitation = Multisine::log_spaced(N, o.frequencies, 1.0);
  std::vector<double> rms(C);
  for (std::size_t c = 0; c < C; ++c) {
    const sim::ChannelSpec& spec = runs.front()->channel(c);
    if (!std::isfinite(spec.actuator_limit) || !(spec.actuator_limit > 0))
      throw MarginsError(fmt::format(
          "the {} channel's actuator has no limit: the injection is a fraction of it", spec.name));
    rms[c] = o.amplitude * spec.actuator_limit;
    runs.push_back(assemble(extended));
  }
  for (std::size_t r = 0; r <= C; ++r) {
    sim::LoopBreak b;
    b.channel = r == 0 ? 0 : r - 1;
    b.injected.assign(static_cast<std::size_t>(K + 1), 0.0);
    if (r > 0)
      for (std::int64_t k = K - 2 * N; k < K; ++k)
        b.injected[static_cast<std::size_t>(k)] = rms[r - 1] * excitation.value(k - (K - 2 * N));
    runs[r]->keep_spectra(false);
    runs[r]->break_loop(std::move(b));
  }
  tbb::parallel_for(std::size_t{0}, C + 1, [&](std::size_t r) { runs[r]->run(); });
  for (std::size_t r = 0; r <= C; ++r) {
    const sim::RunStatus& s = runs[r]->status();
    if (s.code != sim::RunStatus::Code::finished)
      throw MarginsDiverged(fmt::format(
          "the loop did not hold {}: {} at t = {} s ({}); margins are measured about a loop that "
          "holds",
          r == 0 ? "closed" : "with the " + runs[r]->channel(r - 1).name + " channel excited",
          s.code == sim::RunStatus::Code::diverged ? "diverged" : "stopped", s.t, s.reason));
  }

  MarginsResult result;
  result.scenario = read.scenario.name;
  result.Ts = Ts;
  result.start_s = static_cast<double>(K - 2 * N) * Ts;
  result.record_s = static_cast<double>(N) * Ts;
  // The bins between the excited ones: where a linear loop answers nothing.
  std::vector<std::int64_t> quiet;
  for (std::size_t i = 0; i + 1 < excitation.bins.size(); ++i)
    if (excitation.bins[i + 1] - excitation.bins[i] > 1) quiet.push_back(excitation.bins[i] + 1);
  const sim::LoopBreak& closed = *runs[0]->loop_break();
  for (std::size_t c = 0; c < C; ++c) {
    const sim::LoopBreak& broken = *runs[c + 1]->loop_break();
    const std::vector<double> du_c = difference(broken.computed, closed.computed, K - N, N);
    const std::vector<double> du_p = difference(broken.applied, closed.applied, K - N, N);
    const auto Uc = dft_at(du_c, excitation.bins), Up = dft_at(du_p, excitation.bins);
    ChannelLoop loop;
    loop.channel = runs[c + 1]->channel(c).name;
    loop.actuator_unit = runs[c + 1]->channel(c).actuator_unit;
    loop.rms = rms[c];
    for (std::size_t i = 0; i < excitation.bins.size(); ++i) {
      loop.omega.push_back(2.0 * std::numbers::pi * static_cast<double>(excitation.bins[i]) /
                           (static_cast<double>(N) * Ts));
      loop.loop.push_back(-Uc[i] / Up[i]);
    }
    const double per_bin = rms[c] * excitation.amplitude * static_cast<double>(N) / 2.0;
    double sum = 0.0;
    for (const auto& x : dft_at(du_p, quiet))
      sum += std::norm(x);
    loop.distortion =
        quiet.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(quiet.size())) / per_bin;
    loop.margins = sim::stability_margins(loop.omega, loop.loop);
    result.channels.push_back(std::move(loop));
  }
  return result;
}

std::vector<double> loop_phase_deg(const ChannelLoop& loop) {
  std::vector<double> phase = sim::unwrapped_phase_deg(loop.loop);
  if (phase.empty()) return phase;
  // The phase where it is read: at the gain crossover (interpolated in log ω), else the first.
  double at = phase.front();
  const double wc = loop.margins.crossover;
  for (std::size_t i = 0; std::isfinite(wc) && i + 1 < loop.omega.size(); ++i)
    if (loop.omega[i] <= wc && wc <= loop.omega[i + 1]) {
      const double f = std::log(wc / loop.omega[i]) / std::log(loop.omega[i + 1] / loop.omega[i]);
      at = phase[i] + f * (phase[i + 1] - phase[i]);
    }
  const double shift = -360.0 * std::ceil(at / 360.0);  // at + shift ∈ (−360°, 0°]
  for (double& p : phase)
    p += shift;
  return phase;
}

std::string injection_words(const ChannelLoop& loop) {
  if (loop.actuator_unit == "rad") return md_number(loop.rms * kDeg) + "°";
  return md_number(loop.rms) + " " + loop.actuator_unit;
}

std::string margins_markdown(const MarginsResult& r) {
  std::string md = fmt::format(
      "# Stability margins: {}\n\nEach channel's loop broken at its actuator command, the "
      "others closed; a multisine of {} frequencies added from t = {} s, the response over the "
      "last {} s (docs/margins.md).\n\n",
      md_cell(r.scenario), r.channels.empty() ? 0 : r.channels.front().omega.size(),
      md_number(r.start_s), md_number(r.record_s));
  md +=
      "| channel | gain margin | gain reduction margin | phase margin | delay margin | peak "
      "sensitivity | distortion |\n|---|---|---|---|---|---|---|\n";
  for (const ChannelLoop& c : r.channels) {
    const sim::StabilityMargins& m = c.margins;
    md += fmt::format("| {} | {} | {} | {} | {} | {} at {} rad/s | {} % |\n", md_cell(c.channel),
                      md_margin(m.gain_margin_db, m.gain_margin_at, " dB"),
                      md_margin(m.gain_reduction_db, m.gain_reduction_at, " dB"),
                      md_margin(m.phase_margin_deg, m.crossover, "°"),
                      std::isfinite(m.delay_margin_s) ? md_number(m.delay_margin_s) + " s" : "none",
                      md_number(m.peak_sensitivity), md_number(m.peak_sensitivity_at),
                      md_number(100.0 * c.distortion));
  }
  for (const ChannelLoop& c : r.channels)
    if (!c.linear())
      md += fmt::format(
          "\nThe {} loop does not answer the injection linearly here (distortion {} % > {} %): "
          "its margins are not those of a linear loop. Measure about a steady run (random "
          "disturbances and noise off), or with a larger --amplitude when a deadband or an "
          "encoder step swallows the injection.\n",
          md_cell(c.channel), md_number(100.0 * c.distortion),
          md_number(100.0 * ChannelLoop::kLinearDistortion));
  return md;
}

std::string loop_response_csv(const MarginsResult& r) {
  std::string csv = "channel,omega_rad_s,loop_magnitude,loop_phase_deg,sensitivity_magnitude\n";
  for (const ChannelLoop& c : r.channels) {
    const std::vector<double> phase = loop_phase_deg(c);
    for (std::size_t i = 0; i < c.omega.size(); ++i) {
      csv += c.channel + ",";
      append_number(csv, c.omega[i]);
      csv += ",";
      append_number(csv, std::abs(c.loop[i]));
      csv += ",";
      append_number(csv, phase[i]);
      csv += ",";
      append_number(csv, 1.0 / std::abs(1.0 + c.loop[i]));
      csv += "\n";
    }
  }
  return csv;
}

std::string margins_json(const MarginsResult& r) {
  std::string j = fmt::format(
      "{{\n  \"scenario\": {},\n  \"control_period_s\": {},\n  \"injection_start_s\": {},\n  "
      "\"record_s\": {},\n  \"channels\": {{",
      quoted_string(r.scenario), json_number(r.Ts), json_number(r.start_s),
      json_number(r.record_s));
  for (std::size_t i = 0; i < r.channels.size(); ++i) {
    const ChannelLoop& c = r.channels[i];
    const sim::StabilityMargins& m = c.margins;
    j += fmt::format(
        "{}\n    {}: {{\n      \"injection_rms\": {},\n      \"injection_unit\": {},\n      "
        "\"frequencies\": {},\n      \"distortion\": {},\n      \"linear\": {},\n      "
        "\"gain_margin_db\": {},\n      "
        "\"gain_margin_rad_s\": {},\n      \"gain_reduction_margin_db\": {},\n      "
        "\"gain_reduction_margin_rad_s\": {},\n      \"phase_margin_deg\": {},\n      "
        "\"crossover_rad_s\": {},\n      \"delay_margin_s\": {},\n      \"peak_sensitivity\": "
        "{},\n      \"peak_sensitivity_rad_s\": {}\n    }}",
        i == 0 ? "" : ",", quoted_string(c.channel), json_number(c.rms),
        quoted_string(c.actuator_unit), c.omega.size(), json_number(c.distortion),
        c.linear() ? "true" : "false", json_number(m.gain_margin_db), json_number(m.gain_margin_at),
        json_number(m.gain_reduction_db), json_number(m.gain_reduction_at),
        json_number(m.phase_margin_deg), json_number(m.crossover), json_number(m.delay_margin_s),
        json_number(m.peak_sensitivity), json_number(m.peak_sensitivity_at));
  }
  j += "\n  }\n}\n";
  return j;
}

std::string margins_json_member(const MarginsResult& r) {
  std::string j = margins_json(r);
  j.pop_back();  // the final line break
  std::string indented;
  for (const char ch : j) {
    indented += ch;
    if (ch == '\n') indented += "  ";
  }
  return indented;
}

}  // namespace afsmc::io
