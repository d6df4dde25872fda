#include "afsmc_io/campaign_record.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "afsmc_io/metric_fields.hpp"

namespace afsmc::io {

const char* to_string(RunOutcome outcome) noexcept {
  switch (outcome) {
    case RunOutcome::not_run:
      return "not_run";
    case RunOutcome::finished:
      return "finished";
    case RunOutcome::diverged:
      return "diverged";
    case RunOutcome::bad_input:
      return "bad_input";
  }
  return "?";
}

namespace {

//! The metric_fields() a campaign keeps of each channel (in metric_fields()' order).
constexpr std::array<std::string_view, 6> kCampaignBases{"iae",
                                                         "settling_time",
                                                         "steady_state_error",
                                                         "actuator_variation",
                                                         "high_frequency_power",
                                                         "saturation_fraction"};

}  // namespace

std::vector<CampaignMetric> campaign_metrics(const sim::Run& run) {
  std::vector<CampaignMetric> metrics;
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    const sim::ChannelSpec& channel = run.channel(c);
    for (const MetricField& f : metric_fields(channel, ChannelMetricsResult{}))
      if (std::find(kCampaignBases.begin(), kCampaignBases.end(), f.base) != kCampaignBases.end())
        metrics.push_back({channel.name + "_" + f.name,
                           f.unit.empty() ? "1" : f.unit,
                           f.base,
                           static_cast<int>(c),
                           {},
                           f.base == "steady_state_error"});
  }
  for (std::size_t c = 0; c < run.channel_count(); ++c) {
    const sim::ChannelSpec& channel = run.channel(c);
    const std::string unit = output_unit(channel);
    metrics.push_back({fmt::format("final_{}_error_{}", channel.name, unit_in_name(unit)),
                       unit,
                       "final_error",
                       static_cast<int>(c),
                       {},
                       true});
  }
  for (const sim::FinalAcceptance& f : run.acceptance().finals) {
    std::string unit = f.unit;  // "deg" for an angle; else the column's SI unit
    if (unit.empty())
      for (const sim::ColumnInfo& info : run.column_info())
        if (info.name == f.column) unit = info.unit;
    const std::string name = unit.empty()
                                 ? "final_" + f.column
                                 : fmt::format("final_{}_{}", f.column, unit_in_name(unit));
    metrics.push_back({name, unit.empty() ? "1" : unit, "final_state", -1, f.column, true});
  }
  return metrics;
}

}  // namespace afsmc::io
