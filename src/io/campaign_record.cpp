#include "afsmc_io/campaign_record.hpp"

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

const std::array<CampaignMetric, kCampaignMetricCount>& campaign_metrics() noexcept {
  static const std::array<CampaignMetric, kCampaignMetricCount> metrics{{
      {"depth_iae_m_s", "m·s", false},
      {"depth_settling_time_s", "s", false},
      {"depth_steady_state_error_m", "m", true},
      {"depth_actuator_variation_deg_per_s", "deg/s", false},
      {"depth_high_frequency_power_deg2", "deg²", false},
      {"depth_saturation_fraction", "1", false},
      {"heading_iae_deg_s", "deg·s", false},
      {"heading_settling_time_s", "s", false},
      {"heading_steady_state_error_deg", "deg", true},
      {"heading_actuator_variation_deg_per_s", "deg/s", false},
      {"heading_high_frequency_power_deg2", "deg²", false},
      {"heading_saturation_fraction", "1", false},
      {"final_depth_error_m", "m", true},
      {"final_heading_error_deg", "deg", true},
  }};
  return metrics;
}

}  // namespace afsmc::io
