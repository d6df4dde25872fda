#include "afsmc_io/run_outputs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "afsmc/sim/background_sink.hpp"
#include "afsmc_io/acceptance.hpp"
#include "afsmc_io/atomic_file.hpp"
#include "afsmc_io/csv_writer.hpp"
#include "afsmc_io/metric_fields.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {

//! A law's report as the members of a JSON object (the caller writes the braces).
class JsonMembers final : public ReportSink {
 public:
  explicit JsonMembers(std::string& out, int indent) : out_(out), indent_(indent) {}
  void number(std::string_view key, double value) override { member(key, json_number(value)); }
  void integer(std::string_view key, std::int64_t value) override {
    member(key, fmt::format("{}", value));
  }
  void boolean(std::string_view key, bool value) override { member(key, value ? "true" : "false"); }
  void text(std::string_view key, std::string_view value) override {
    member(key, quoted_string(value));
  }
  void numbers(std::string_view key, std::span<const double> values) override {
    std::string list;
    for (std::size_t i = 0; i < values.size(); ++i)
      list += (i ? ", " : "") + json_number(values[i]);
    member(key, "[" + list + "]");
  }
  void begin_object(std::string_view key) override {
    member(key, "{");
    firsts_.push_back(true);
  }
  void end_object() override {
    firsts_.pop_back();
    out_ += "}";
  }
  //! Adds `key: value` (value already JSON).
  void member(std::string_view key, const std::string& value) {
    if (!firsts_.back()) out_ += firsts_.size() > 1 ? ", " : ",\n";
    if (firsts_.size() == 1) out_.append(static_cast<std::size_t>(indent_), ' ');
    out_ += quoted_string(key) + ": " + value;
    firsts_.back() = false;
  }

 private:
  std::string& out_;
  int indent_;
  std::vector<bool> firsts_{true};
};

void channel_json(std::string& out, const sim::Run& run, std::size_t c) {
  const ChannelMetricsResult m = run.metrics(c);
  out += "{\n";
  JsonMembers j(out, 4);
  run.report(c, j);
  j.text("unit", output_unit(run.channel(c)));
  j.text("actuator_unit", actuator_unit(run.channel(c)));
  for (const MetricField& f : metric_fields(run.channel(c), m))
    j.number(f.name, f.value);
  if (const auto d = run.sliding(c)) {
    const SlidingFields f = sliding_fields(run.channel(c), run.sliding_spec(c), *d);
    j.begin_object("sliding");
    j.text("band_source", run.sliding_spec(c).band_source);
    j.text("s_unit", run.sliding_spec(c).unit);
    for (const MetricField& x : f.sliding)
      j.number(x.name, x.value);
    j.end_object();
    j.begin_object("lyapunov");
    for (const MetricField& x : f.lyapunov)
      j.number(x.name, x.value);
    j.end_object();
  }
  j.begin_object("spectrum");
  for (const MetricField& x : spectrum_fields(run.channel(c), run.spectrum(c)))
    j.number(x.name, x.value);
  j.end_object();
  // What is wrong, in words: the law's own findings, then those of its sliding variable.
  std::vector<std::string> warnings = run.law(c).warnings;
  if (const auto d = run.sliding(c))
    for (std::string& w : sim::sliding_warnings(*d, run.status().t))
      warnings.push_back(std::move(w));
  std::string list = "[";
  for (std::size_t k = 0; k < warnings.size(); ++k)
    list += (k ? ", " : "") + quoted_string(warnings[k]);
  j.member("warnings", list + "]");
  out += "\n  }";
}

}  // namespace

std::string trajectory_csv(const Trajectory& trajectory) {
  std::string out;
  for (std::size_t c = 0; c < trajectory.columns(); ++c)
    out += (c ? "," : "") + trajectory.names()[c];
  out += '\n';
  std::vector<double> values(trajectory.columns());
  std::vector<char> line(csv_line_max(trajectory.columns()));
  for (std::size_t r = 0; r < trajectory.rows(); ++r) {
    for (std::size_t c = 0; c < trajectory.columns(); ++c)
      values[c] = trajectory.at(r, c);
    out.append(line.data(), write_csv_line(line.data(), values));
  }
  return out;
}

std::string spectrum_column(const sim::ChannelSpec& channel) {
  return fmt::format("psd_{}_{}_per_hz", channel.actuator,
                     unit_in_name(squared_unit(actuator_unit(channel))));
}

std::vector<sim::SpectrumResult> writable_spectra(const sim::Run& run) {
  std::vector<sim::SpectrumResult> spectra;
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    sim::SpectrumResult p = run.spectrum(c);
    if (p.segments == 0 || (c > 0 && p.segment != spectra.front().segment)) return {};
    const double us = actuator_scale(run.channel(c));
    for (std::size_t k = 0; k < p.bins(); ++k) {
      p.psd[k] = p.psd[k] * us * us;
      if (!std::isfinite(p.psd[k])) return {};
    }
    spectra.push_back(p);
  }
  return spectra;
}

std::string spectrum_csv(const sim::Run& run) {
  const std::vector<sim::SpectrumResult> spectra = writable_spectra(run);
  if (spectra.empty()) return {};
  std::string out = "f_hz";
  for (std::size_t c = 0; c < run.channel_count(); ++c)
    out += "," + spectrum_column(run.channel(c));
  out += '\n';
  std::vector<double> values(spectra.size() + 1);
  std::vector<char> line(csv_line_max(values.size()));
  for (std::size_t k = 0; k < spectra.front().bins(); ++k) {
    values[0] = spectra.front().frequency(k);
    for (std::size_t c = 0; c < spectra.size(); ++c)
      values[c + 1] = spectra[c].psd[k];
    out.append(line.data(), write_csv_line(line.data(), values));
  }
  return out;
}

std::string actuator_window_csv(const sim::Run& run) {
  std::vector<sim::ActuatorWindowResult> windows;
  std::string out;
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    windows.push_back(run.actuator_window(c));
    if (windows.back().size() < 2 || windows.back().size() != windows.front().size()) return {};
    const std::string& a = run.channel(c).actuator;
    out += fmt::format("{}t_{},{},{}_cmd", c ? "," : "", a, a, a);
  }
  if (windows.empty()) return {};
  out += '\n';
  std::vector<double> values(3 * windows.size());
  std::vector<char> line(csv_line_max(values.size()));
  for (std::size_t i = 0; i < windows.front().size(); ++i) {
    for (std::size_t c = 0; c < windows.size(); ++c) {
      values[3 * c] = windows[c].t[i];
      values[3 * c + 1] = windows[c].actual[i];
      values[3 * c + 2] = windows[c].command[i];
    }
    out.append(line.data(), write_csv_line(line.data(), values));
  }
  return out;
}

std::string metrics_json(const sim::Run& run, const Scenario& s, std::string_view margins) {
  const auto& status = run.status();
  std::string out = "{\n";
  JsonMembers top(out, 2);
  top.text("scenario", s.name);
  top.text("plant", kPlants.name(s.plant));
  top.text("status", sim::to_string(status.code));
  top.text("status_reason", status.reason);
  top.number("end_time_s", status.t);
  top.integer("seed", s.simulation.seed);
  const Acceptance a = evaluate_acceptance(run);
  std::string acceptance = "{\n";
  {
    JsonMembers j(acceptance, 4);
    j.boolean("passed", a.passed() && status.code == sim::RunStatus::Code::finished);
    j.number("settle_s", a.settle_s);
    j.number("hold_s", a.hold_s);
    j.boolean("finite", a.finite);
    for (std::size_t i = 0; i < a.channels.size(); ++i) {
      const ChannelAcceptance& c = a.channels[i];
      // The actuator in the unit metrics.json reports it in (degrees for radians).
      const std::string unit = actuator_unit(run.channel(i));
      const double actuator = c.max_abs_actuator * actuator_scale(run.channel(i));
      j.begin_object(c.name);
      j.boolean("passed", c.passed);
      j.text("unit", c.unit);
      j.number("tolerance", c.tolerance);
      j.number("held_from_s", c.held_from_s);
      j.number("judged_from_s", c.judged_from_s);
      j.number("final_error", c.final_error);
      j.number("max_settled_error", c.max_settled_error);
      j.number("max_abs_actuator_" + unit_in_name(unit), actuator);
      j.end_object();
    }
    if (!a.finals.empty()) {
      j.begin_object("final_states");
      for (const sim::FinalAcceptance& f : a.finals) {
        j.begin_object(f.column);
        j.boolean("passed", f.passed);
        j.text("unit", f.unit);
        j.number("limit", f.limit);
        j.number("final_value", f.final_value);
        j.end_object();
      }
      j.end_object();
    }
  }
  top.member("acceptance", acceptance + "\n  }");
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    std::string channel;
    channel_json(channel, run, c);
    top.member(run.channel(c).name, channel);
  }
  if (!margins.empty()) top.member("margins", std::string(margins));
  out += "\n}\n";
  return out;
}

RunWriter::RunWriter(std::filesystem::path dir, sim::Run& run, bool background)
    : dir_(std::move(dir)) {
  std::filesystem::create_directories(dir_);
  trajectory_ = std::make_unique<CsvWriter>(dir_ / "trajectory.csv");
  if (background) {
    background_ = std::make_unique<sim::BackgroundSink>(*trajectory_);
    run.attach(*background_);
  } else {
    run.attach(*trajectory_);
  }
}

RunWriter::RunWriter(RunWriter&&) noexcept = default;
RunWriter& RunWriter::operator=(RunWriter&&) noexcept = default;
RunWriter::~RunWriter() = default;

namespace {

// What follows trajectory.csv once a run has ended.
void write_after_the_run(const std::filesystem::path& dir, const sim::Run& run, const Scenario& s,
                         std::string_view margins) {
  write_file_atomically(dir / "scenario.resolved.toml", to_toml(s));
  if (const std::string spectrum = spectrum_csv(run); !spectrum.empty())
    write_file_atomically(dir / "spectrum.csv", spectrum);
  if (const std::string window = actuator_window_csv(run); !window.empty())
    write_file_atomically(dir / "actuator_window.csv", window);
  write_file_atomically(dir / "metrics.json", metrics_json(run, s, margins));
}

}  // namespace

void RunWriter::finish(const sim::Run& run, const Scenario& s, std::string_view margins) {
  if (background_) background_->finish();
  trajectory_->finish();
  write_after_the_run(dir_, run, s, margins);
}

void write_run_files(const std::filesystem::path& dir, const sim::Run& run, const Scenario& s) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "trajectory.csv", trajectory_csv(run.trajectory()));
  write_after_the_run(dir, run, s, {});
}

}  // namespace afsmc::io
