#include "afsmc_io/metric_fields.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

//! Appends the field `base` (named with its unit as it goes into a name).
void add_field(std::vector<MetricField>& to, std::string base, double value,
               const std::string& unit, std::string meaning) {
  std::string name = base;
  if (!unit.empty()) name += "_" + unit_in_name(unit);
  to.push_back({std::move(name), std::move(base), value, unit, std::move(meaning)});
}

}  // namespace

std::string output_unit(const sim::ChannelSpec& channel) {
  return channel.angle ? "deg" : channel.unit;
}

std::string actuator_unit(const sim::ChannelSpec& channel) {
  return channel.actuator_unit == "rad" ? "deg" : channel.actuator_unit;
}

double actuator_scale(const sim::ChannelSpec& channel) {
  return channel.actuator_unit == "rad" ? kDeg : 1.0;
}

std::string unit_in_name(std::string_view unit) {
  std::string out;
  for (std::size_t i = 0; i < unit.size();) {
    if (unit.substr(i).starts_with("·")) {
      out += '_';
      i += std::string_view("·").size();
    } else if (unit.substr(i).starts_with("²")) {
      out += '2';
      i += std::string_view("²").size();
    } else if (unit.substr(i).starts_with("Hz")) {  // lower case, as in f_hz
      out += "hz";
      i += 2;
    } else if (unit[i] == '/') {
      out += "_per_";
      ++i;
    } else {
      out += unit[i++];
    }
  }
  return out;
}

std::string squared_unit(std::string_view unit) {
  if (unit.empty()) return {};
  std::string out;
  for (std::size_t i = 0; i < unit.size();) {
    const std::size_t dot = unit.find("·", i), slash = unit.find('/', i);
    const std::size_t end = std::min(dot, slash);
    out += unit.substr(i, end - i);
    out += "²";
    if (end == std::string_view::npos) break;
    const std::size_t step = end == dot ? std::string_view("·").size() : 1;
    out += unit.substr(end, step);
    i = end + step;
  }
  return out;
}

std::vector<MetricField> metric_fields(const sim::ChannelSpec& channel,
                                       const ChannelMetricsResult& m) {
  const std::string y = output_unit(channel), u = actuator_unit(channel);
  const double ys = channel.angle ? kDeg : 1.0, us = actuator_scale(channel);
  std::vector<MetricField> f;
  add_field(f, "iae", m.iae * ys, y + "·s", "∫|e|dt, e = reference − output");
  add_field(f, "itae", m.itae * ys, y + "·s²", "∫t|e|dt");
  add_field(f, "overshoot", m.overshoot * 100.0, "percent",
            "largest excursion beyond the final reference, in % of the step");
  add_field(f, "rise_time", m.rise_time, "s",
            "from 10 % to 90 % of the step (NaN: 90 % never reached)");
  add_field(f, "settling_time", m.settling_time, "s",
            "from then on |e| stays within 2 % of the step (NaN: never settled)");
  add_field(f, "steady_state_error", m.steady_state_error * ys, y,
            "mean of e over the last 10 % of the run");
  add_field(f, "steady_state_abs_error", m.steady_state_abs_error * ys, y,
            "largest |e| over the last 10 % of the run");
  add_field(f, "control_effort", m.control_effort * us * us, squared_unit(u) + "·s",
            "∫a²dt of the actual actuator a");
  add_field(f, "actuator_variation", m.total_variation_rate * us, u + "/s",
            "Σ|a_k − a_(k−1)| / elapsed time: how fast the actuator moves on average");
  add_field(f, "high_frequency_power", m.high_frequency_power * us * us, squared_unit(u),
            "power of the actuator signal above 1 Hz (chattering index)");
  add_field(f, "saturation_fraction", m.saturation_fraction, "",
            "fraction of the time with the actuator at its limit");
  return f;
}

namespace {

// One table for several channels' fields (the same fields in the same order for each).
std::string fields_markdown(const std::vector<sim::ChannelSpec>& channels,
                            const std::vector<std::vector<MetricField>>& fields) {
  std::string md = "| metric |";
  std::string rule = "|---|";
  for (const sim::ChannelSpec& c : channels) {
    md += fmt::format(" {} ({}) |", c.name, output_unit(c));
    rule += "---|";
  }
  md += " unit | meaning |\n" + rule + "---|---|\n";
  for (std::size_t k = 0; !fields.empty() && k < fields.front().size(); ++k) {
    md += fmt::format("| {} |", fields.front()[k].base);
    std::vector<std::string> units;
    for (const auto& f : fields) {
      md += fmt::format(" `{}` |", f[k].name);
      if (!f[k].unit.empty() && std::find(units.begin(), units.end(), f[k].unit) == units.end())
        units.push_back(f[k].unit);
    }
    md += fmt::format(" {} | {} |\n",
                      units.empty() ? "—" : fmt::format("{}", fmt::join(units, " / ")),
                      md_cell(fields.front()[k].meaning));
  }
  return md;
}

}  // namespace

SlidingFields sliding_fields(const sim::ChannelSpec& channel, const sim::SlidingSpec& spec,
                             const sim::SlidingDiagnosticsResult& d) {
  const std::string u = actuator_unit(channel);
  const double us = actuator_scale(channel);
  SlidingFields f;
  add_field(
      f.sliding, "band", d.band, spec.unit,
      "Φ: |s| ≤ Φ counts as sliding (the law's boundary layer, else its dead zone, else 0.05)");
  add_field(f.sliding, "reaching_time", d.reaching_time, "s",
            "first time |s| ≤ Φ (NaN: never reached)");
  add_field(f.sliding, "fraction_in_band", d.fraction_in_band, "",
            "of the time after reaching, the fraction with |s| ≤ Φ");
  add_field(
      f.sliding, "saturated_fraction", d.saturated_fraction, "",
      "fraction of the control periods whose command was cut to the actuator limit (where the "
      "Lyapunov argument of Eqs. (57)–(58) does not apply)");
  const std::string v = squared_unit(spec.unit);
  add_field(f.lyapunov, "v_final", d.v_final, v,
            "V_s = ½s², the measurable part of Eq. (57), at the end");
  add_field(f.lyapunov, "v_max_after_reaching", d.v_max_after_reaching, v,
            "largest V_s after reaching the band");
  add_field(f.lyapunov, "kappa_final", d.kappa_final * us, u,
            "κ̂ at the end (adaptive laws; else NaN)");
  add_field(f.lyapunov, "kappa_growth_rate", d.kappa_growth_rate * us, u + "/s",
            "mean dκ̂/dt over the last 10 % of the run (adaptive laws; else NaN)");
  return f;
}

std::vector<MetricField> spectrum_fields(const sim::ChannelSpec& channel,
                                         const sim::SpectrumResult& spectrum) {
  const sim::SpectrumResult& p = spectrum;
  const std::string u = actuator_unit(channel);
  const double us = actuator_scale(channel);
  const bool has = p.segments > 0;
  const double nan = std::nan("");
  std::vector<MetricField> f;
  const std::string u2 = squared_unit(u);
  add_field(f, "segment", has ? static_cast<double>(p.segment) * p.sample_period : nan, "s",
            "length of Welch's segments (Hann window, half overlap, mean removed)");
  add_field(f, "segments", static_cast<double>(p.segments), "",
            "segments averaged (0: run too short)");
  add_field(f, "resolution", has ? p.resolution() : nan, "Hz", "bin spacing Δf = 1/segment");
  const auto num = [](double hz) {  // 0.1 → "0p1": no dot in a name
    std::string s = fmt::format("{:g}", hz);
    std::replace(s.begin(), s.end(), '.', 'p');
    return s;
  };
  const auto& e = kSpectrumBandEdgesHz;
  const double inf = std::numeric_limits<double>::infinity();
  add_field(f, fmt::format("power_below_{}hz", num(e.front())),
            p.band_power(0.0, e.front()) * us * us, u2,
            fmt::format("actuator power below {:g} Hz (each segment's mean excluded)", e.front()));
  for (std::size_t i = 0; i + 1 < e.size(); ++i)
    add_field(f, fmt::format("power_{}_to_{}hz", num(e[i]), num(e[i + 1])),
              p.band_power(e[i], e[i + 1]) * us * us, u2,
              fmt::format("actuator power from {:g} to {:g} Hz", e[i], e[i + 1]));
  add_field(
      f, fmt::format("power_above_{}hz", num(e.back())), p.band_power(e.back(), inf) * us * us, u2,
      fmt::format("actuator power above {:g} Hz, up to the Nyquist frequency 1/(2·Ts)", e.back()));
  const double total = p.band_power(0.0, inf);
  add_field(f, "rms", std::sqrt(total) * us, u, "√(Σ P_k·Δf): rms of the actuator about its mean");
  add_field(f, "fraction_above_1hz", has && total > 0.0 ? p.band_power(1.0, inf) / total : nan, "",
            "of that power, the fraction above 1 Hz");
  double peak = nan;
  if (has) {
    std::size_t best = 1;
    for (std::size_t k = 1; k < p.bins(); ++k)
      if (p.psd[k] > p.psd[best]) best = k;
    peak = p.frequency(best);
  }
  add_field(f, "peak_frequency", peak, "Hz", "frequency of the largest density (above 0 Hz)");
  return f;
}

std::string metric_fields_markdown(const std::vector<sim::ChannelSpec>& channels) {
  std::vector<std::vector<MetricField>> fields;
  fields.reserve(channels.size());
  for (const sim::ChannelSpec& c : channels)
    fields.push_back(metric_fields(c, ChannelMetricsResult{}));
  return fields_markdown(channels, fields);
}

std::string sliding_fields_markdown(const std::vector<sim::ChannelSpec>& channels,
                                    const std::vector<sim::SlidingSpec>& specs) {
  std::vector<std::vector<MetricField>> fields;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    SlidingFields f = sliding_fields(channels[c], specs.at(c), {});
    for (MetricField& m : f.sliding)
      m.name = "sliding." + m.name;
    for (MetricField& m : f.lyapunov)
      m.name = "lyapunov." + m.name;
    f.sliding.insert(f.sliding.end(), f.lyapunov.begin(), f.lyapunov.end());
    fields.push_back(std::move(f.sliding));
  }
  return fields_markdown(channels, fields);
}

std::string spectrum_fields_markdown(const std::vector<sim::ChannelSpec>& channels) {
  std::vector<std::vector<MetricField>> fields;
  for (const sim::ChannelSpec& c : channels) {
    std::vector<MetricField> f = spectrum_fields(c, {});
    for (MetricField& m : f)
      m.name = "spectrum." + m.name;
    fields.push_back(std::move(f));
  }
  return fields_markdown(channels, fields);
}

}  // namespace afsmc::io
