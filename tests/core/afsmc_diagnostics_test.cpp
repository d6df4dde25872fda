// Diagnostics that discriminate (afsmc_diagnostics.hpp): a healthy robust AFSMC and four mutants
// of it — B̂'s adaptation with the wrong sign, κ̂'s with the wrong sign, the control direction d
// flipped, and no boundary layer under measurement noise — fly the same first-order sliding
// dynamics ṡ = f(t) + u (d = +1, |u| ≤ 1, an unknown drift f the fuzzy map must learn). Each
// mutant must raise a warning the healthy law (with or without the noise) does not.
#include "afsmc/control/afsmc_diagnostics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "afsmc/random.hpp"
#include "afsmc/sim/sliding_diagnostics.hpp"

namespace {

using afsmc::AfsmcDiagnostics;
using afsmc::AfsmcDiagnosticsResult;
using afsmc::AfsmcParameters;
using afsmc::AfsmcState;
using afsmc::GaussianPartition;

// The two initial maps a user meets: the robust presets' B̂(0) = 0 (docs/results.md, "The
// initial fuzzy map") and the paper's rising map of Section 5.1.
enum class InitialMap { zero, papers };
constexpr std::array kMaps{InitialMap::zero, InitialMap::papers};
const char* name(InitialMap m) {
  return m == InitialMap::zero ? "B(0) = 0" : "paper's B(0)";
}

// The robust preset of robust-disturbed.toml on a unit actuator.
AfsmcParameters robust(InitialMap map = InitialMap::zero) {
  AfsmcParameters p;
  p.partition = GaussianPartition::evenly_spaced(6, 1.0);
  p.b0 = afsmc::RuleVector::Zero(6);
  if (map == InitialMap::papers) p.b0 << -0.5, -0.25, -0.05, 0.05, 0.25, 0.5;
  p.alpha1 = 10;
  p.alpha2 = 8;
  p.boundary_layer = 0.05;
  p.freeze_on_saturation = true;
  p.adapt_on_s_delta = afsmc::SDeltaAdaptation::kappa;
  p.b_min = -0.5;
  p.b_max = 0.5;
  p.leakage = 0.05;
  p.leakage_bound = 0.3;
  p.u_max = 1.0;
  p.direction = 1.0;
  return p;
}

enum class Mutant { none, b_sign, kappa_sign };

struct Flight {
  AfsmcDiagnosticsResult result;
  std::vector<std::string> warnings;
  double final_abs_s = 0;
};

// 200 s at Ts = 0.01 from s = 0.5; the law sees s plus white noise of `noise` (seeded). Its
// warnings are those a run's metrics.json lists per channel: the AFSMC's and the sliding ones.
Flight fly(const AfsmcParameters& p, Mutant mutant, double noise) {
  p.validate();
  AfsmcState x = afsmc::initial_state(p);
  AfsmcDiagnostics diagnostics;
  constexpr double kDuration = 200.0;
  afsmc::sim::SlidingDiagnostics sliding(p.boundary_layer > 0 ? p.boundary_layer : 0.05, kDuration);
  afsmc::NormalGenerator normal(42);
  constexpr double kTs = 0.01;
  double s = 0.5;
  for (int k = 0; k < static_cast<int>(kDuration / kTs); ++k) {
    const double t = k * kTs;
    const double measured = s + noise * normal();
    const afsmc::RuleVector b_before = x.b_hat;
    const double kappa_before = x.kappa_hat;
    const afsmc::AfsmcOutput out = afsmc::step(p, x, measured, kTs);
    if (mutant == Mutant::b_sign)  // the same update, the other way
      for (Eigen::Index r = 0; r < x.b_hat.size(); ++r)
        x.b_hat[r] = std::clamp(2.0 * b_before[r] - x.b_hat[r], p.b_min, p.b_max);
    if (mutant == Mutant::kappa_sign)
      x.kappa_hat = std::clamp(2.0 * kappa_before - x.kappa_hat, 0.0, p.kappa_max);
    diagnostics.update(p, kappa_before, x, out, measured);
    sliding.update(t, kTs, {measured, kappa_before, out.u != out.u_unsaturated});
    const double f = 0.2 + 0.3 * std::sin(0.3 * t);
    s += kTs * (f + out.u);  // ṡ = f + u: d = +1
  }
  Flight flight{diagnostics.result(p, x), {}, std::abs(s)};
  flight.warnings = afsmc::afsmc_warnings(flight.result);
  for (std::string& w : afsmc::sim::sliding_warnings(sliding.result(), kDuration))
    flight.warnings.push_back(std::move(w));
  return flight;
}

std::string joined(const std::vector<std::string>& w) {
  std::string out;
  for (const std::string& x : w)
    out += "\n  " + x;
  return out;
}

bool warns(const Flight& f, const std::string& words) {
  for (const std::string& w : f.warnings)
    if (w.find(words) != std::string::npos) return true;
  return false;
}

TEST(AfsmcDiagnostics, AHealthyRobustLawRaisesNoWarningWithOrWithoutNoise) {
  for (const InitialMap map : kMaps)
    for (const double noise : {0.0, 0.005}) {
      const Flight f = fly(robust(map), Mutant::none, noise);
      EXPECT_TRUE(f.warnings.empty()) << name(map) << ", noise " << noise << joined(f.warnings);
      EXPECT_LT(f.final_abs_s, 0.1) << name(map) << ", noise " << noise;
      // adapted towards stabilizing
      EXPECT_GE(f.result.slope_end, f.result.slope_start) << name(map) << ", noise " << noise;
    }
}

TEST(AfsmcDiagnostics, BHatAdaptingTheWrongWayIsNamed) {
  for (const InitialMap map : kMaps) {
    // With the projection: B̂ runs to a bound and stays there.
    const Flight f = fly(robust(map), Mutant::b_sign, 0.0);
    EXPECT_TRUE(warns(f, "B̂ sat on a projection bound")) << name(map) << joined(f.warnings);
    // Without it: B̂ turns the map's slope against the control direction.
    AfsmcParameters free = robust(map);
    free.b_min = -std::numeric_limits<double>::infinity();
    free.b_max = std::numeric_limits<double>::infinity();
    const Flight g = fly(free, Mutant::b_sign, 0.0);
    EXPECT_TRUE(warns(g, "slope at s = 0 against the control direction"))
        << name(map) << joined(g.warnings);
    EXPECT_LT(g.result.slope_end, g.result.slope_start) << name(map);
    // the healthy law without it
    EXPECT_TRUE(fly(free, Mutant::none, 0.0).warnings.empty()) << name(map);
  }
}

TEST(AfsmcDiagnostics, KappaAdaptingTheWrongWayIsNamed) {
  for (const InitialMap map : kMaps) {
    const Flight f = fly(robust(map), Mutant::kappa_sign, 0.0);
    EXPECT_TRUE(warns(f, "κ̂ did not rise")) << name(map) << joined(f.warnings);
  }
}

TEST(AfsmcDiagnostics, AFlippedControlDirectionIsNamed) {
  for (const InitialMap map : kMaps) {
    AfsmcParameters p = robust(map);
    p.direction = -1.0;  // the plant's is +1
    const Flight f = fly(p, Mutant::none, 0.0);
    EXPECT_FALSE(f.warnings.empty()) << name(map) << joined(f.warnings);
    EXPECT_GT(f.final_abs_s, 0.1) << name(map);  // and it does not slide
  }
}

TEST(AfsmcDiagnostics, NoBoundaryLayerUnderNoiseIsNamedAsChattering) {
  for (const InitialMap map : kMaps) {
    AfsmcParameters p = robust(map);
    p.boundary_layer = 0;
    p.adapt_on_s_delta = afsmc::SDeltaAdaptation::none;
    const Flight f = fly(p, Mutant::none, 0.005);
    EXPECT_TRUE(warns(f, "chattering")) << name(map) << joined(f.warnings);
  }
}

TEST(AfsmcDiagnostics, TheSlopeOfTheInitialMapIsThePapersPositiveFeedback) {
  // B̂(0) = [−0.5 … 0.5] rises with s: against d = +1 it is positive feedback at s = 0.
  const AfsmcParameters p = robust(InitialMap::papers);
  EXPECT_LT(afsmc::stabilizing_slope(p, p.b0), 0.0);
  afsmc::RuleVector flipped = -p.b0;
  EXPECT_DOUBLE_EQ(afsmc::stabilizing_slope(p, flipped), -afsmc::stabilizing_slope(p, p.b0));
  EXPECT_EQ(afsmc::stabilizing_slope(robust(InitialMap::zero), robust().b0), 0.0);
}

}  // namespace
