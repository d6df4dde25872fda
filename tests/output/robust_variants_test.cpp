// Pure law vs the robust modifications of docs/design.md §3.3 on the shipped paper cases: the
// boundary layer lowers the chattering index on the same run, and over an hour of noisy
// measurements the pure law's κ̂ keeps growing while the dead-zone variant's stays bounded.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "afsmc_io/acceptance.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace {

namespace fs = std::filesystem;

std::unique_ptr<afsmc::sim::Run> fly(const std::string& scenario, std::vector<std::string> sets) {
  const fs::path file = fs::path(AFSMC_SOURCE_DIR) / "scenarios" / (scenario + ".toml");
  auto sim = afsmc::io::prepare_run(file, sets);
  (void)sim->record();
  sim->run();
  EXPECT_EQ(sim->status().code, afsmc::sim::RunStatus::Code::finished) << sim->status().reason;
  return sim;
}

// An hour with the sensor noise of docs/results.md, logged every second.
const std::vector<std::string> kNoisyHour = {
    "simulation.duration_s=3600", "simulation.log_period_s=1", "sensors.z_m=0.02",
    "sensors.theta_deg=0.1",      "sensors.q_deg_s=0.2",       "sensors.psi_deg=0.1",
    "sensors.r_deg_s=0.2"};

const std::vector<std::string> kBoundaryLayer = {
    "depth.afsmc.boundary_layer=0.05", "heading.afsmc.boundary_layer=0.05",
    "depth.afsmc.freeze_on_saturation=true", "heading.afsmc.freeze_on_saturation=true"};

TEST(RobustVariants, BoundaryLayerLowersTheChatteringIndex) {
  const auto pure = fly("paper-nominal", {});
  const auto smooth = fly("paper-nominal", kBoundaryLayer);
  for (const auto& [p, s] : {std::pair{pure->metrics(0), smooth->metrics(0)},
                             std::pair{pure->metrics(1), smooth->metrics(1)}}) {
    EXPECT_LT(s.total_variation_rate, 0.01 * p.total_variation_rate);
    EXPECT_LT(s.high_frequency_power, 0.01 * p.high_frequency_power);
  }
}

// κ̂ of a channel at the logged time closest to t.
double kappa_at(const afsmc::Trajectory& tr, const char* column, double t) {
  const auto time = tr.column("t");
  std::size_t best = 0;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (std::abs(time[i] - t) < std::abs(time[best] - t)) best = i;
  return tr.column(column)[best];
}

// The hour-long flights test numbers, not memory safety (the short runs cover the same code
// under the sanitizers): in a sanitizer build they would take minutes, and are skipped there.
#ifdef AFSMC_SANITIZED_BUILD
#define SKIP_HOUR_LONG_FLIGHTS() GTEST_SKIP() << "an hour of flight: Release builds only"
#else
#define SKIP_HOUR_LONG_FLIGHTS() (void)0
#endif

TEST(RobustVariants, OverAnHourOfNoiseThePureLawWindsUpAndTheDeadZoneDoesNot) {
  SKIP_HOUR_LONG_FLIGHTS();
  const std::vector<std::string>& noisy = kNoisyHour;
  const auto pure = fly("paper-disturbed", noisy);
  std::vector<std::string> dead_zone = noisy;
  dead_zone.insert(dead_zone.end(), kBoundaryLayer.begin(), kBoundaryLayer.end());
  dead_zone.insert(dead_zone.end(), {"depth.afsmc.dead_zone=0.05", "heading.afsmc.dead_zone=0.05"});
  const auto bounded = fly("paper-disturbed", dead_zone);
  for (const char* column : {"kappa_pitch", "kappa_yaw"}) {
    const double pure_half = kappa_at(pure->trajectory(), column, 1800.0);
    const double pure_end = kappa_at(pure->trajectory(), column, 3600.0);
    EXPECT_GT(pure_end, 1.5 * pure_half) << column;  // still growing after half an hour
    EXPECT_GT(pure_end, 50.0) << column;
    const double dz_half = kappa_at(bounded->trajectory(), column, 1800.0);
    const double dz_end = kappa_at(bounded->trajectory(), column, 3600.0);
    EXPECT_LT(dz_end, 1.0) << column;
    EXPECT_LE(dz_end - dz_half, 1e-3) << column;  // no growth in the second half hour
  }
  // Both still hold the depth and the heading.
  EXPECT_LT(std::abs(bounded->metrics(0).steady_state_error), 0.5);
  EXPECT_LT(std::abs(bounded->metrics(1).steady_state_error), afsmc::deg2rad(1.0));
}

// The diagnostics of every run (metrics.json's `sliding` and `lyapunov`): the paper's pure law
// commands beyond the fin limit in almost every control period, where Eqs. (57)–(58) do not
// apply, and its κ̂ still grows at the end; the robust law is inside its boundary layer and
// unsaturated nearly all the time, its κ̂ far slower.
TEST(RobustVariants, DiagnosticsShowWhereTheLyapunovArgumentApplies) {
  const auto pure = fly("paper-nominal", {});
  const auto robust = fly("robust-nominal", {});
  for (std::size_t c = 0; c < 2; ++c) {
    const auto p = pure->sliding(c), r = robust->sliding(c);
    ASSERT_TRUE(p && r);
    EXPECT_GT(p->saturated_fraction, 0.99) << c;
    EXPECT_LT(r->saturated_fraction, 0.05) << c;
    EXPECT_EQ(robust->sliding_spec(c).band_source, "boundary_layer");
    EXPECT_EQ(pure->sliding_spec(c).band_source, "default");
    EXPECT_GT(p->kappa_growth_rate, 0.01) << c;  // rad/s (0.6°/s): still winding up at 200 s
    EXPECT_LT(std::abs(r->kappa_growth_rate), 0.01 * p->kappa_growth_rate) << c;
    EXPECT_LT(r->reaching_time, 5.0) << c;
    EXPECT_GT(r->fraction_in_band, 0.99) << c;
  }
}

// The robust presets (κ̂ on s_Δ, switching σ, projection) stop their estimates under an hour of
// sensor noise: κ̂ does not grow over the last 10 % of the run and B̂'s distance from B̂(0) stays
// at or below M0 (+ 0.05) all hour: it changes by less than 0.01 in the second half hour, or is
// still approaching M0 from below (the tuned depth α1 = 1.1 takes ≈ 2 h under this noise; it is
// then held at 0.30 to 6 h, docs/results.md). Two negative controls that the
// same measures catch: the pure law, and the same preset without s_Δ and σ (its κ̂ still winds up
// inside the boundary layer).
TEST(RobustVariants, TheRobustPresetsEstimatesStopGrowingUnderNoise) {
  SKIP_HOUR_LONG_FLIGHTS();
  const std::vector<std::string>& noisy = kNoisyHour;
  const auto robust = fly("robust-disturbed", noisy);
  const auto pure = fly("paper-disturbed", noisy);
  std::vector<std::string> old = noisy;
  for (const char* c : {"depth", "heading"})
    for (const char* k : {".afsmc.adapt_on_s_delta=none", ".afsmc.leakage=0"})
      old.push_back(std::string(c) + k);
  const auto winding = fly("robust-disturbed", old);
  // flight-ready.toml (20 Hz, delay, 1 s servos, the same noise through its Kalman filters): the
  // same stop on the loop a vehicle flies, over 4 h (its pitch B̂ reaches M0 in ≈ 1.5 h).
  const auto flight_ready =
      fly("flight-ready", {"simulation.duration_s=14400", "simulation.log_period_s=10"});
  for (const afsmc::sim::Run* run : {robust.get(), flight_ready.get()}) {
    const afsmc::Trajectory& tr = run->trajectory();
    const double end = run == robust.get() ? 3600.0 : 14400.0;
    for (std::size_t c = 0; c < 2; ++c) {
      const std::string suffix = std::string(c == 0 ? "pitch" : "yaw") +
                                 (run == robust.get() ? " (robust)" : " (flight-ready)");
      const std::string channel = c == 0 ? "pitch" : "yaw";
      EXPECT_EQ(run->sliding(c)->kappa_growth_rate, 0.0) << suffix;
      // ‖B̂(t) − B̂(0)‖: the switching σ holds it near M0 = 0.3; it neither grows nor drifts.
      constexpr double kM0 = 0.3;
      const auto distance = [&](double t) {
        double d2 = 0.0;
        for (int r = 0; r < 6; ++r) {
          const std::string b = "b_" + channel + "_" + std::to_string(r);
          const double d = kappa_at(tr, b.c_str(), t) - kappa_at(tr, b.c_str(), 0.0);
          d2 += d * d;
        }
        return std::sqrt(d2);
      };
      for (double t = 0.0; t <= end; t += 60.0)
        EXPECT_LT(distance(t), kM0 + 0.05) << suffix << " at " << t << " s";
      if (distance(end) < kM0 - 0.01)  // still approaching M0
        EXPECT_GT(distance(end), distance(end / 2)) << suffix;
      else
        EXPECT_LT(std::abs(distance(end) - distance(end / 2)), 0.01) << suffix;
    }
    EXPECT_TRUE(afsmc::io::evaluate_acceptance(*run).passed());
  }
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_GT(pure->sliding(c)->kappa_growth_rate, 0.005) << c;
    EXPECT_GT(winding->sliding(c)->kappa_growth_rate, 1e-4) << c;
  }
}

}  // namespace
