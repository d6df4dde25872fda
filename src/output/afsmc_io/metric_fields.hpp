#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "afsmc/sim/channel_metrics.hpp"
#include "afsmc/sim/channel_spec.hpp"
#include "afsmc/sim/sliding_diagnostics.hpp"
#include "afsmc/sim/welch_spectrum.hpp"

namespace afsmc::io {

//! The unit a channel's output is reported in: degrees for an angle, else its SI unit.
[[nodiscard]] std::string output_unit(const sim::ChannelSpec& channel);
//! The unit its actuator is reported in: degrees for "rad", else its SI unit.
[[nodiscard]] std::string actuator_unit(const sim::ChannelSpec& channel);
//! The factor from the actuator's SI unit to the one it is reported in: 180/π for "rad", else 1.
[[nodiscard]] double actuator_scale(const sim::ChannelSpec& channel);
//! The unit as it goes into a name: "deg", "m", "N_m", "hz" ("·" → "_", "²" → "2", "/" → "_per_",
//! "Hz" → "hz").
[[nodiscard]] std::string unit_in_name(std::string_view unit);

//! The unit of a square, each factor squared: "deg" → "deg²", "rad/s" → "rad²/s²", "N·m" →
//! "N²·m²"; "" → "".
[[nodiscard]] std::string squared_unit(std::string_view unit);

//! One reported metric of a channel, the same in metrics.json, comparison.csv/json/md and
//! runs.csv: its name with its unit (iae_deg_s: every angle in degrees, the unit in the name),
//! its value in that unit, the unit as printed, and what it means.
struct MetricField {
  std::string name;     //!< e.g. "iae_deg_s"
  std::string base;     //!< the name without its unit, e.g. "iae"
  double value = 0;     //!< in `unit`
  std::string unit;     //!< e.g. "deg·s"
  std::string meaning;  //!< one line
};

//! The metrics of a channel (afsmc::ChannelMetricsResult) as reported, in a fixed order.
[[nodiscard]] std::vector<MetricField> metric_fields(const sim::ChannelSpec& channel,
                                                     const ChannelMetricsResult& metrics);

//! A channel's sliding and Lyapunov diagnostics as reported (metrics.json's `sliding` and
//! `lyapunov` objects of each channel), in a fixed order.
struct SlidingFields {
  std::vector<MetricField> sliding, lyapunov;
};
[[nodiscard]] SlidingFields sliding_fields(const sim::ChannelSpec& channel,
                                           const sim::SlidingSpec& spec,
                                           const sim::SlidingDiagnosticsResult& diagnostics);

//! The frequency bands of a channel's actuator spectrum as reported [Hz], edges in order: the
//! powers below 0.1 Hz (slow manoeuvring), 0.1–1 Hz (the vehicle's own dynamics), 1–10 Hz and
//! above 10 Hz (chattering, beyond what a fin servo should be asked to follow).
inline constexpr std::array<double, 3> kSpectrumBandEdgesHz{0.1, 1.0, 10.0};

//! A channel's actuator spectrum (metrics.json's `spectrum` object of each channel): segment,
//! resolution, the power in each band of kSpectrumBandEdgesHz, the rms, the fraction above
//! 1 Hz and the frequency of the largest density, in the actuator's reporting unit (degrees for
//! radians). NaN where the run was too short for a spectrum.
[[nodiscard]] std::vector<MetricField> spectrum_fields(const sim::ChannelSpec& channel,
                                                       const sim::SpectrumResult& spectrum);

//! The reference table of the metrics of `channels` (docs/outputs.md): one row per metric, its
//! name for each channel, its units and meaning — generated from metric_fields, so that the
//! page cannot drift from what is written.
[[nodiscard]] std::string metric_fields_markdown(const std::vector<sim::ChannelSpec>& channels);
//! The same for the sliding and Lyapunov diagnostics (names prefixed with their object).
[[nodiscard]] std::string sliding_fields_markdown(const std::vector<sim::ChannelSpec>& channels,
                                                  const std::vector<sim::SlidingSpec>& specs);
//! The same for the spectrum (names prefixed with "spectrum.").
[[nodiscard]] std::string spectrum_fields_markdown(const std::vector<sim::ChannelSpec>& channels);

}  // namespace afsmc::io
