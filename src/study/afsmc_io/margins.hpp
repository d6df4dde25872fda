#pragma once

#include <complex>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "afsmc/sim/stability_margins.hpp"

namespace afsmc::io {

//! Margins that cannot be measured (a bad option, a loop that does not hold): nothing written.
class MarginsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

//! A loop that did not hold while it was measured (it diverged): margins need a loop that holds.
class MarginsDiverged : public MarginsError {
 public:
  using MarginsError::MarginsError;
};

//! What `afsmc margins` is asked to do (docs/margins.md).
struct MarginsOptions {
  std::filesystem::path scenario_file;
  std::vector<std::string> sets;  //!< --set arguments, as for run
  //! T [s]: the record, one period of the multisine; its frequencies are multiples of 2π/T up to
  //! the Nyquist frequency π/Ts.
  double record_s = 100.0;
  int frequencies = 40;     //!< at most this many log-spaced frequencies
  double amplitude = 0.01;  //!< the injection's RMS, a fraction of the channel's actuator limit
};

//! One channel's loop, broken at its actuator command.
struct ChannelLoop {
  std::string channel;                     //!< e.g. "heading"
  std::string actuator_unit;               //!< "rad", "N", "N·m"
  double rms = 0;                          //!< the injection's RMS [actuator_unit]
  std::vector<double> omega;               //!< [rad/s]
  std::vector<std::complex<double>> loop;  //!< L(jω) = −ΔU_c/ΔU_p
  //! The response at the bins between the excited ones (what is not linear, and any remaining
  //! noise), as a fraction of the injection's amplitude per bin: RMS over those bins.
  double distortion = 0;
  sim::StabilityMargins margins;

  //! Above this distortion the loop does not answer the injection linearly (a limit cycle, a
  //! disturbance that carries it across its nonlinearities, a noise the injection is lost in):
  //! its margins are not those of a linear loop and are flagged so.
  static constexpr double kLinearDistortion = 0.1;
  [[nodiscard]] bool linear() const noexcept { return distortion <= kLinearDistortion; }
};

struct MarginsResult {
  std::string scenario;  //!< its name
  double Ts = 0;         //!< control period [s]
  double start_s = 0;    //!< the injection starts here: the scenario's end
  double record_s = 0;   //!< T, a whole number of periods; the record is the run's last T
  std::vector<ChannelLoop> channels;
};

//! Flies the scenario past its end by two records T with each channel's loop broken in turn at
//! its command (sim::LoopBreak), a log-spaced Schroeder multisine added there from the scenario's
//! end on (one period to settle, one recorded), and once with nothing added, on the same seed;
//! from the differences, L(jω) per channel and its margins (sim::stability_margins). The other
//! channels stay closed (loop-at-a-time margins). Throws MarginsError for a bad option, an
//! actuator without a limit; MarginsDiverged for a loop that diverges; ScenarioError for a bad
//! scenario.
[[nodiscard]] MarginsResult measure_margins(const MarginsOptions& options);

//! ∠L(jω) [deg] along the grid, unwrapped and shifted by whole turns so that it lies in
//! (−360°, 0°] at the gain crossover (at the lowest frequency when there is none): the −180°
//! line is then the one the margins are read against.
[[nodiscard]] std::vector<double> loop_phase_deg(const ChannelLoop& loop);
//! The injection's RMS in words: "0.0136°" for an angle, "0.2 N" otherwise.
[[nodiscard]] std::string injection_words(const ChannelLoop& loop);

//! The margins as a Markdown table (margins.md), the response as CSV (loop_response.csv:
//! channel, omega_rad_s, loop_magnitude, loop_phase_deg, sensitivity_magnitude) and everything as
//! JSON (margins.json; an infinite margin is null).
[[nodiscard]] std::string margins_markdown(const MarginsResult& result);
[[nodiscard]] std::string loop_response_csv(const MarginsResult& result);
[[nodiscard]] std::string margins_json(const MarginsResult& result);
//! The same object as a member of metrics.json's top level (its lines indented by two more).
[[nodiscard]] std::string margins_json_member(const MarginsResult& result);

}  // namespace afsmc::io
