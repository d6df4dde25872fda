#include "afsmc_io/comparison.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "afsmc/math/angle.hpp"
#include "afsmc_io/metric_fields.hpp"
#include "afsmc_io/run_outputs.hpp"
#include "afsmc_io/text_format.hpp"

namespace afsmc::io {

namespace {

//! Entry e's metrics of channel c as reported (metric_fields).
std::vector<MetricField> fields(const ComparisonEntry& e, std::size_t c) {
  if (c >= e.channels.size() || c >= e.metrics.size())
    throw std::invalid_argument("comparison: the entry of " + e.controller + " has no channel " +
                                std::to_string(c));
  return metric_fields(e.channels[c], e.metrics[c]);
}

//! A table number: 4 significant digits, scientific notation for the very small and large.
std::string table_number(double v) {
  if (!std::isfinite(v)) return "—";
  const double a = std::abs(v);
  return a != 0.0 && (a < 1e-3 || a >= 1e5) ? fmt::format("{:.3e}", v) : fmt::format("{:.4g}", v);
}

}  // namespace

std::string comparison_csv(const std::vector<ComparisonEntry>& entries) {
  std::string out = "controller,status,passed";
  if (!entries.empty())
    for (std::size_t c = 0; c < entries.front().channels.size(); ++c)
      for (const MetricField& f : fields(entries.front(), c))
        out += fmt::format(",{}_{}", entries.front().channels[c].name, f.name);
  out += '\n';
  for (const auto& e : entries) {
    out += fmt::format("{},{},{}", e.controller, e.status, e.acceptance.passed() ? 1 : 0);
    for (std::size_t c = 0; c < entries.front().channels.size(); ++c)
      for (const MetricField& f : fields(e, c)) {
        out += ',';
        append_number(out, f.value);
      }
    out += '\n';
  }
  return out;
}

std::string comparison_json(const std::string& scenario,
                            const std::vector<ComparisonEntry>& entries) {
  std::string out =
      fmt::format("{{\n  \"scenario\": {},\n  \"controllers\": [\n", quoted_string(scenario));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    out +=
        fmt::format(R"(    {{"controller": {}, "status": "{}", "passed": {}, "run_dir": {})",
                    quoted_string(e.controller), e.status, e.acceptance.passed() ? "true" : "false",
                    quoted_string(e.run_dir.filename().string()));
    for (std::size_t c = 0; c < entries.front().channels.size(); ++c) {
      out += fmt::format(", {}: {{", quoted_string(e.channels.at(c).name));
      const std::vector<MetricField> f = fields(e, c);
      for (std::size_t k = 0; k < f.size(); ++k)
        out += fmt::format("{}\"{}\": {}", k ? ", " : "", f[k].name, json_number(f[k].value));
      out += "}";
    }
    out += i + 1 < entries.size() ? "},\n" : "}\n";
  }
  return out + "  ]\n}\n";
}

std::string comparison_markdown(const std::string& scenario,
                                const std::vector<ComparisonEntry>& entries) {
  // Angles (an output or an actuator in radians) are reported in degrees.
  const bool angles =
      !entries.empty() &&
      std::any_of(entries.front().channels.begin(), entries.front().channels.end(),
                  [](const sim::ChannelSpec& c) { return c.angle || c.actuator_unit == "rad"; });
  std::string md = fmt::format(
      "# Comparison on `{}`\n\nSame plant, same disturbance realization (same seed; the "
      "plant's disturbance columns checked equal), same references for every controller.{}\n",
      md_cell(scenario), angles ? " Angles in degrees." : "");
  for (std::size_t c = 0; !entries.empty() && c < entries.front().channels.size(); ++c) {
    md += fmt::format("\n## {}\n\n| controller | status | passed |",
                      entries.front().channels.at(c).name);
    const std::vector<MetricField> head = fields(entries.front(), c);
    for (const MetricField& f : head)
      md += f.unit.empty() ? fmt::format(" {} |", f.base)
                           : fmt::format(" {} [{}] |", f.base, f.unit == "percent" ? "%" : f.unit);
    md += "\n|---|---|---|";
    for (std::size_t k = 0; k < head.size(); ++k)
      md += "---|";
    md += "\n";
    for (const auto& e : entries) {
      md += fmt::format(
          "| {} | {} | {} |", md_cell(e.controller), e.status,
          c < e.acceptance.channels.size() && e.acceptance.channels[c].passed ? "yes" : "no");
      for (const MetricField& f : fields(e, c))
        md += fmt::format(" {} |", table_number(f.value));
      md += "\n";
    }
  }
  md += fmt::format(
      "\n`passed`: the channel held within its tolerance {} to its end, its actuator within its "
      "limit. high_frequency_power: power of the actual actuator signal above 1 Hz (chattering "
      "index).\n",
      entries.empty() ? std::string("where judged")
                      : judged_window_words(entries.front().acceptance));
  return md;
}

}  // namespace afsmc::io
