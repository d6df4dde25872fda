// The baselines of docs/design.md §3.4 (docs/baselines.md) flown on the shipped paper cases through
// --set-style overrides: what each achieves against the paper-reproduction acceptance (depth
// ±0.5 m and heading ±1° held to the end, fins within their limit), and the documented reason
// where it does not.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include "afsmc/math/angle.hpp"
#include "afsmc_io/acceptance.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "reference_csv.hpp"

namespace {

namespace fs = std::filesystem;

struct FlownRun {
  afsmc::Scenario scenario;
  afsmc::io::Acceptance acceptance;
  afsmc::ChannelMetricsResult depth, heading;
  std::vector<double> t, z, delta_s;
};

FlownRun fly(const std::string& name, const std::vector<std::string>& sets) {
  const fs::path file = fs::path(AFSMC_SOURCE_DIR) / "scenarios" / (name + ".toml");
  FlownRun run{afsmc::io::load_scenario(file, sets), {}, {}, {}, {}, {}, {}};
  const auto sim = afsmc::io::prepare_run(file, sets);
  (void)sim->record();
  sim->run();
  EXPECT_EQ(sim->status().code, afsmc::sim::RunStatus::Code::finished) << sim->status().reason;
  run.acceptance = afsmc::io::evaluate_acceptance(*sim);
  run.depth = sim->metrics(0);
  run.heading = sim->metrics(1);
  for (const char* c : {"t", "z", "delta_s"}) {
    const auto col = sim->trajectory().column(c);
    (c[0] == 't' ? run.t : c[0] == 'z' ? run.z : run.delta_s).assign(col.begin(), col.end());
  }
  return run;
}

std::string describe(const FlownRun& r) {
  std::ostringstream s;
  const auto& d = r.acceptance.channel("depth");
  const auto& h = r.acceptance.channel("heading");
  s << "depth held from " << d.held_from_s << " s (final error " << d.final_error
    << " m), heading held from " << h.held_from_s << " s (final error " << h.final_error
    << " deg), max fin " << afsmc::rad2deg(std::max(d.max_abs_actuator, h.max_abs_actuator))
    << " deg";
  return s.str();
}

// Fossen's integral SMC on both channels (outer depth loop with integral action, Nomoto heading
// model): meets the acceptance on both paper cases, without the depth offset of Eq. (80).
TEST(Baselines, IntegralSmcMeetsTheAcceptanceOnBothPaperCases) {
  for (const char* name : {"paper-nominal", "paper-disturbed"}) {
    const FlownRun r =
        fly(name, {"depth.controller=integral_smc", "heading.controller=integral_smc"});
    EXPECT_TRUE(r.acceptance.passed()) << name << ": " << describe(r);
    EXPECT_LT(std::abs(r.acceptance.channel("depth").final_error), 0.02) << name;
    EXPECT_LT(std::abs(r.acceptance.channel("heading").final_error), 0.2) << name;
  }
}

// The fair baseline of the robust presets: their conventional SMC has a boundary layer like the
// AFSMC's (each tuned alike, docs/tuning.md; it shares the channel's depth integral and pitch
// limit), holds both channels on both robust cases with a smooth fin (pure SMC: stern-plane TV of
// 600-1400 deg/s, docs/results.md), and leaves the steady heading offset the adaptive law learns
// away in calm water.
TEST(Baselines, RobustPresetsFlyTheSmcWithABoundaryLayerLikeTheAfsmcs) {
  FlownRun calm, learnt;  // robust-nominal: the SMC and the AFSMC
  for (const char* name : {"robust-nominal", "robust-disturbed"}) {
    const afsmc::Scenario s = afsmc::io::load_scenario(
        fs::path(AFSMC_SOURCE_DIR) / "scenarios" / (std::string(name) + ".toml"), {});
    const auto& depth = s.config_of<afsmc::plants::remus100::Remus100Plant>().depth.laws;
    const auto& heading = s.config_of<afsmc::plants::remus100::Remus100Plant>().heading.laws;
    for (const auto* laws : {&depth, &heading}) {
      EXPECT_GT(laws->get<afsmc::SmcLaw>().boundary_layer, 0.0) << name;
      EXPECT_GT(laws->get<afsmc::AfsmcLaw>().boundary_layer, 0.0) << name;
    }
    const FlownRun smc = fly(name, {"depth.controller=smc", "heading.controller=smc"});
    const FlownRun adaptive = fly(name, {});
    if (std::string_view(name) == "robust-nominal") {
      calm = smc;
      learnt = adaptive;
    }
    EXPECT_TRUE(smc.acceptance.passed()) << name << ": " << describe(smc);
    EXPECT_LT(afsmc::rad2deg(smc.depth.total_variation_rate), 5.0) << name;
    EXPECT_LT(afsmc::rad2deg(smc.heading.total_variation_rate), 15.0) << name;
    // What the adaptation buys on these cases, both tuned alike: less heading IAE than the SMC
    // (which has no integral action in heading), with no more rudder activity.
    EXPECT_LT(adaptive.heading.iae, 0.9 * smc.heading.iae) << name;
    EXPECT_LT(adaptive.heading.total_variation_rate, smc.heading.total_variation_rate) << name;
  }
  EXPECT_GT(afsmc::rad2deg(calm.heading.steady_state_error), 0.05);
  EXPECT_LT(std::abs(afsmc::rad2deg(learnt.heading.steady_state_error)), 0.01);
}

// The heading PID (pole placement on the Nomoto model) meets the heading acceptance on both
// paper cases; the depth channel flies integral SMC here.
TEST(Baselines, HeadingPidMeetsTheAcceptanceOnBothPaperCases) {
  for (const char* name : {"paper-nominal", "paper-disturbed"}) {
    const FlownRun r = fly(name, {"depth.controller=integral_smc", "heading.controller=pid"});
    EXPECT_TRUE(r.acceptance.passed()) << name << ": " << describe(r);
  }
}

// Prestero's depth autopilot exactly as in data/remus100-prestero2001.csv (γ = −0.772 rad/m,
// Kp = 10.345, td = 0.21 s) with the 20° pitch-command limit cannot hold 10 m on the nominal
// plant: its gains were designed on the thesis's linear model, whose stern-plane gain is about
// 2.4 times the nonlinear model's, so on the canonical model the inner pitch loop is
// under-damped relative to the steep outer loop, and the −9.3° trim fin leaves only 4.3° of
// nose-up authority within ±13.6°. Leaving the dive it falls into a saturated limit cycle of
// about 1.5 m peak to peak. This documents that; the next test, the remedies of
// docs/baselines.md.
TEST(Baselines, PresteroDepthPidLimitCyclesOnTheNominalPlant) {
  const FlownRun r = fly("paper-nominal", {"depth.controller=pid", "heading.controller=pid"});
  // Over the last 100 s: a bounded oscillation through 10 m, outside ±0.5 m much of the time,
  // lopsided towards the deep side (4.3° of nose-up fin to recover against 22.9° nose down).
  double lo = 1e9, hi = -1e9, mean = 0, outside = 0;
  int crossings = 0, n = 0;
  for (std::size_t i = 1; i < r.t.size(); ++i) {
    if (r.t[i] < 100.0) continue;
    lo = std::min(lo, r.z[i]);
    hi = std::max(hi, r.z[i]);
    mean += r.z[i];
    outside += std::abs(r.z[i] - 10.0) > 0.5 ? 1.0 : 0.0;
    ++n;
    if ((r.z[i] - 10.0) * (r.z[i - 1] - 10.0) < 0.0) ++crossings;
  }
  mean /= n;
  EXPECT_GT(outside / n, 0.3) << describe(r);  // the acceptance's ±0.5 m is not held
  EXPECT_GT(hi - lo, 1.0);                     // not settling
  EXPECT_LT(hi - lo, 3.0);                     // but bounded
  EXPECT_GE(crossings, 10);                    // oscillating about the depth
  EXPECT_GT(mean, 10.0);
  EXPECT_LT(mean, 11.0);
  EXPECT_GT(r.depth.saturation_fraction, 0.5);  // the stern planes at their limit most of the time
  EXPECT_LE(r.acceptance.channel("depth").max_abs_actuator, afsmc::deg2rad(13.6) * (1 + 1e-12));
}

// Remedy 1: more pitch damping (td = 0.5 s) and Prestero's steep outer loop holds the depth; a
// small offset remains, as it must without integral action: at rest the inner loop needs
// e_θ = −δs_trim/Kp to hold the trim fin, hence z̃ = (θ_trim + e_θ)/γ > 0 (above the depth).
// Remedy 2 (an outer integral, beyond Prestero) removes the offset.
TEST(Baselines, DampedPresteroPidHoldsTheDepthAndTheOuterIntegralRemovesTheOffset) {
  const FlownRun pd = fly("paper-nominal",
                          {"depth.controller=pid", "heading.controller=pid", "depth.pid.td_s=0.5"});
  EXPECT_TRUE(pd.acceptance.passed()) << describe(pd);
  EXPECT_GT(pd.acceptance.channel("depth").final_error, 0.02);
  EXPECT_LT(pd.acceptance.channel("depth").final_error, 0.1);
  const FlownRun pid =
      fly("paper-nominal", {"depth.controller=pid", "heading.controller=pid", "depth.pid.td_s=0.5",
                            "depth.pid.outer_integral_gain=0.05"});
  EXPECT_TRUE(pid.acceptance.passed()) << describe(pid);
  EXPECT_LT(std::abs(pid.acceptance.channel("depth").final_error), 0.005);
}

// The defaults of [depth.pid] are Prestero's gains as data/remus100-prestero2001.csv gives them.
TEST(Baselines, DepthPidDefaultsArePresterosGains) {
  std::map<std::string, double> controller;
  for (const auto& [name, value] : reference_csv_values("controller"))
    controller[name] = std::stod(value);
  ASSERT_EQ(controller.size(), 3U);
  const afsmc::plants::remus100::DepthConfig depth;
  const auto& inner = depth.laws.get<afsmc::PidLaw>();
  const auto& outer = *depth.outer_loop("pid");
  EXPECT_EQ(inner.kp, controller.at("ctrl_pitch_Kp"));
  EXPECT_EQ(inner.td_s, controller.at("ctrl_pitch_td"));
  EXPECT_EQ(outer.gamma, controller.at("ctrl_depth_gamma"));
  EXPECT_TRUE(std::isinf(inner.ti_s));        // a PD inner loop
  EXPECT_EQ(outer.outer_integral_gain, 0.0);  // a proportional outer loop
}

}  // namespace
