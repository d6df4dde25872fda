#include "afsmc_io/metric_fields.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <numbers>

#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
}  // namespace

std::string output_unit(const sim::ChannelSpec& channel) {
  return channel.angle ? "deg" : channel.unit;
}

std::string actuator_unit(const sim::ChannelSpec& channel) {
  return channel.actuator_unit == "rad" ? "deg" : channel.actuator_unit;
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
    } else if (unit[i] == '/') {
      out += "_per_";
      ++i;
    } else {
      out += unit[i++];
    }
  }
  return out;
}

std::vector<MetricField> metric_fields(const sim::ChannelSpec& channel,
                                       const ChannelMetricsResult& m) {
  const std::string y = output_unit(channel), u = actuator_unit(channel);
  const double ys = channel.angle ? kDeg : 1.0, us = channel.actuator_unit == "rad" ? kDeg : 1.0;
  std::vector<MetricField> f;
  const auto add = [&](std::string base, double value, const std::string& unit,
                       std::string meaning) {
    std::string name = base;
    if (!unit.empty()) name += "_" + unit_in_name(unit);
    f.push_back({std::move(name), std::move(base), value, unit, std::move(meaning)});
  };
  add("iae", m.iae * ys, y + "·s", "∫|e|dt, e = reference − output");
  add("itae", m.itae * ys, y + "·s²", "∫t|e|dt");
  add("overshoot", m.overshoot * 100.0, "percent",
      "largest excursion beyond the final reference, in % of the step");
  add("rise_time", m.rise_time, "s", "from 10 % to 90 % of the step (NaN: 90 % never reached)");
  add("settling_time", m.settling_time, "s",
      "from then on |e| stays within 2 % of the step (NaN: never settled)");
  add("steady_state_error", m.steady_state_error * ys, y,
      "mean of e over the last 10 % of the run");
  add("steady_state_abs_error", m.steady_state_abs_error * ys, y,
      "largest |e| over the last 10 % of the run");
  add("control_effort", m.control_effort * us * us, u + "²·s", "∫a²dt of the actual actuator a");
  add("actuator_variation", m.total_variation_rate * us, u + "/s",
      "Σ|a_k − a_(k−1)| / elapsed time: how fast the actuator moves on average");
  add("high_frequency_power", m.high_frequency_power * us * us, u + "²",
      "power of the actuator signal above 1 Hz (chattering index)");
  add("saturation_fraction", m.saturation_fraction, "",
      "fraction of the time with the actuator at its limit");
  return f;
}

std::string metric_fields_markdown(const std::vector<sim::ChannelSpec>& channels) {
  std::vector<std::vector<MetricField>> fields;
  fields.reserve(channels.size());
  for (const sim::ChannelSpec& c : channels)
    fields.push_back(metric_fields(c, ChannelMetricsResult{}));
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

}  // namespace afsmc::io
