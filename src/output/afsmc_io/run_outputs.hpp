#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "afsmc/scenario.hpp"
#include "afsmc/sim/run.hpp"
#include "afsmc/sim/trajectory.hpp"

namespace afsmc::io {

//! trajectory.csv of rows kept in memory (sim::Run::record): a header row of column names, then
//! one row per logged sample; numbers in shortest round-trip form (so equal runs give equal
//! bytes) — the bytes RunWriter streams.
[[nodiscard]] std::string trajectory_csv(const Trajectory& trajectory);

//! metrics.json: the run's status; per channel its law (controller, parameters, final adapted
//! values, outer loop), its unit and metrics; with `margins` (a JSON object: `afsmc run
//! --margins`), a "margins" section.
[[nodiscard]] std::string metrics_json(const sim::Run& run, const Scenario& scenario,
                                       std::string_view margins = {});

//! spectrum.csv: the frequency f_hz of each bin, then per channel the density of its actual
//! actuator (sim::Run::spectrum), psd_ACTUATOR_UNIT2_per_hz (degrees for radians). Empty (no
//! file) when a channel has no spectrum, the channels' segments differ, or a value is not
//! finite.
[[nodiscard]] std::string spectrum_csv(const sim::Run& run);
//! The spectra spectrum.csv holds, one per channel, densities in the reporting unit (°²/Hz for
//! radians); empty under the same conditions as spectrum_csv.
[[nodiscard]] std::vector<sim::SpectrumResult> writable_spectra(const sim::Run& run);
//! The column of spectrum.csv that holds `channel`'s density, e.g. "psd_delta_s_deg2_per_hz".
[[nodiscard]] std::string spectrum_column(const sim::ChannelSpec& channel);

//! actuator_window.csv: per channel, its actuator over the run's last control periods
//! (sim::Run::actuator_window): t_ACTUATOR [s], ACTUATOR (the actual) and ACTUATOR_cmd (the
//! command computed at that sample), in the units of trajectory.csv. Empty (no file) when a
//! channel's window has fewer than two samples (the spectra were not kept, or a one-sample run).
[[nodiscard]] std::string actuator_window_csv(const sim::Run& run);

//! A flown run's files in `dir` (created if needed) from the trajectory it kept in memory
//! (sim::Run::trajectory): trajectory.csv, spectrum.csv, actuator_window.csv, metrics.json,
//! scenario.resolved.toml — the bytes RunWriter writes while a run flies. `dir` is meant to be a
//! staging folder (OutputFolder). std::runtime_error naming a file it could not write.
void write_run_files(const std::filesystem::path& dir, const sim::Run& run, const Scenario& s);

class CsvWriter;
}  // namespace afsmc::io
namespace afsmc::sim {
class BackgroundSink;
}  // namespace afsmc::sim
namespace afsmc::io {

//! A run's output files in `dir`, written as it flies: trajectory.csv streams row by row
//! (CsvWriter, attached to the run before it starts), metrics.json and scenario.resolved.toml
//! follow when it has ended. Memory does not grow with the run. `dir` is meant to be a staging
//! folder (OutputFolder): a run that stops half-way leaves no folder that looks complete.
class RunWriter {
 public:
  //! Creates `dir` (if needed) and trajectory.csv in it, and attaches it to `run`, which must
  //! not have started. With `background`, the rows are formatted and written on a thread of
  //! their own while the run flies (sim::BackgroundSink): for a single run, whose wall time it
  //! nearly halves; a campaign, whose runs fill the cores already, writes in place.
  //! std::runtime_error naming what it cannot create.
  RunWriter(std::filesystem::path dir, sim::Run& run, bool background = true);
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;
  RunWriter(RunWriter&&) noexcept;
  RunWriter& operator=(RunWriter&&) noexcept;
  ~RunWriter();

  //! After the run: completes trajectory.csv, writes spectrum.csv and actuator_window.csv
  //! (when there are),
  //! metrics.json (with `margins`, its "margins" section) and scenario.resolved.toml.
  //! std::runtime_error naming a file it could not write (e.g. the disk is full).
  void finish(const sim::Run& run, const Scenario& scenario, std::string_view margins = {});

 private:
  std::filesystem::path dir_;
  std::unique_ptr<CsvWriter> trajectory_;
  std::unique_ptr<sim::BackgroundSink> background_;
};

}  // namespace afsmc::io
