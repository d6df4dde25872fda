// Scenario files: defaults, strictness, --set overrides, the resolved round trip, and the
// malformed files of tests/data/bad (each names the line and key it must be rejected at).
#include "afsmc_io/scenario_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using afsmc::AfsmcLaw;
using afsmc::Scenario;
using afsmc::io::parse_scenario;
using afsmc::io::ScenarioError;

TEST(ScenarioFile, EmptyFileGivesTheDocumentedDefaults) {
  const Scenario s = parse_scenario("", "empty.toml");
  EXPECT_EQ(s, Scenario{});
  const auto& r = s.config_of<afsmc::plants::remus100::Remus100Plant>();
  EXPECT_EQ(r.depth.laws.controller, "afsmc");
  EXPECT_EQ(r.heading.laws.get<AfsmcLaw>().alpha1, 9.0);  // Section 5.1: steering α1 = 9
  EXPECT_EQ(r.depth.laws.get<AfsmcLaw>().alpha1, 10.0);   // diving α1 = 10
  EXPECT_EQ(r.depth.laws.get<AfsmcLaw>().b0.size(), 6U);
  EXPECT_EQ(r.depth.surface_u0_mps, r.vehicle.u0_mps);
}

TEST(ScenarioFile, ReadsEveryTable) {
  const Scenario s = parse_scenario(R"(
name = "test"
[simulation]
duration_s = 50
step_s = 0.005
control_period_s = 0.01
log_period_s = 0.1
seed = 7
[vehicle]
phi0_deg = 5.0
fin_coefficient_factor = 2.0
[vehicle.coefficients]
Zuuds = -10.0
B = 299
[current]
model = "gauss_markov"
mu0 = 0.1
noise_intensity_mps = 0.05
initial_mps = 0.2
min_mps = 0.0
max_mps = 0.6
direction_deg = 45
[current.direction_process]
mu0 = 0.01
noise_intensity_deg = 2.0
[depth]
controller = "smc"
reference_m = 12
[depth.smc]
delta = 0.3
[heading]
controller = "fixed"
[heading.fixed]
command = -2.5
)",
                                    "full.toml");
  EXPECT_EQ(s.name, "test");
  EXPECT_EQ(s.simulation.duration_s, 50.0);
  EXPECT_EQ(s.simulation.seed, 7);
  const auto& r = s.config_of<afsmc::plants::remus100::Remus100Plant>();
  EXPECT_EQ(r.vehicle.phi0_deg, 5.0);
  ASSERT_EQ(r.vehicle.coefficients.size(), 2U);
  EXPECT_EQ(r.current.model, afsmc::plants::remus100::CurrentModel::gauss_markov);
  EXPECT_EQ(r.current.speed.maximum, 0.6);
  EXPECT_TRUE(r.current.direction_random);
  EXPECT_EQ(r.current.direction_process.initial, 45.0);  // starts at direction_deg
  EXPECT_EQ(r.current.direction_process.mean, 45.0);
  EXPECT_EQ(r.depth.laws.get<afsmc::SmcLaw>().delta, 0.3);
  EXPECT_EQ(r.heading.laws.get<afsmc::FixedLaw>().command, -2.5);
}

TEST(ScenarioFile, ResolvedTomlRoundTripsExactly) {
  const Scenario s = parse_scenario(R"(
[simulation]
duration_s = 123.456789012345
[vehicle]
phi0_deg = 5.000000000000001
[vehicle.coefficients]
Zuuds = -19.28
[current]
model = "gauss_markov"
mu0 = 0.1
noise_intensity_mps = 0.0123456789
max_mps = 0.5
[depth.afsmc]
boundary_layer = 0.05
b_max = 0.3
centres = [-1, -0.6, -0.2, 0.2, 0.6, 1]
widths = [0.4, 0.4, 0.4, 0.4, 0.4, 0.4]
b0 = [-0.1, -0.05, -0.01, 0.01, 0.05, 0.1]
)",
                                    "round.toml");
  const std::string resolved = afsmc::io::to_toml(s);
  const Scenario again = parse_scenario(resolved, "resolved.toml");
  EXPECT_EQ(again, s) << resolved;
  EXPECT_EQ(afsmc::io::to_toml(again), resolved);  // a fixed point
  EXPECT_EQ(parse_scenario(afsmc::io::to_toml(Scenario{}), "defaults.toml"), Scenario{});
}

TEST(ScenarioFile, BaselinesAndSensorsReadAndRoundTrip) {
  const Scenario s = parse_scenario(R"(
[sensors]
z_m = 0.02
theta_deg = 0.1
q_deg_s = 0.25
psi_deg = 0.3
r_deg_s = 0.4
[depth]
controller = "pid"
[depth.pid]
gamma = -0.5
outer_integral_gain = 0.05
theta_max_deg = 15.0
kp = 12.5
td_s = 0.5
ti_s = 7.25
[depth.integral_smc]
gamma = -0.25
lambda = 2.5
anti_windup = false
[heading]
controller = "integral_smc"
[heading.pid]
ti_s = inf
[heading.integral_smc]
lambda = 0.75
k_d = 1.5
k_sigma = 0.125
boundary_layer = 0.0
)",
                                    "baselines.toml");
  const auto& r = s.config_of<afsmc::plants::remus100::Remus100Plant>();
  EXPECT_EQ(r.sensors.z_m, 0.02);
  EXPECT_EQ(r.depth.laws.controller, "pid");
  EXPECT_EQ(r.depth.outer_loop("pid")->gamma, -0.5);
  EXPECT_EQ(r.depth.outer_loop("pid")->theta_max_deg, 15.0);
  EXPECT_EQ(r.depth.laws.get<afsmc::PidLaw>().ti_s, 7.25);
  EXPECT_EQ(r.depth.outer_loop("integral_smc")->gamma, -0.25);
  EXPECT_EQ(r.depth.outer_loop("integral_smc")->outer_integral_gain, 0.05);  // its own default
  EXPECT_FALSE(r.depth.laws.get<afsmc::IntegralSmcLaw>().anti_windup);
  EXPECT_EQ(r.heading.laws.controller, "integral_smc");
  EXPECT_TRUE(std::isinf(r.heading.laws.get<afsmc::PidLaw>().ti_s));
  EXPECT_EQ(r.heading.laws.get<afsmc::PidLaw>().kp, 2.8);  // untouched default
  EXPECT_EQ(r.heading.laws.get<afsmc::IntegralSmcLaw>().k_sigma, 0.125);
  const std::string resolved = afsmc::io::to_toml(s);
  EXPECT_EQ(parse_scenario(resolved, "resolved.toml"), s) << resolved;
  EXPECT_NE(resolved.find("[depth.integral_smc]"), std::string::npos);
  EXPECT_NE(resolved.find("[sensors]"), std::string::npos);
  // Every controller name is accepted on both channels.
  for (const char* c : {"afsmc", "smc", "fixed", "pid", "integral_smc"}) {
    const std::string d = std::string("depth.controller=") + c;
    const std::string h = std::string("heading.controller=") + c;
    EXPECT_EQ(parse_scenario("", "set.toml", {d, h})
                  .config_of<afsmc::plants::remus100::Remus100Plant>()
                  .depth.laws.controller,
              c);
  }
}

TEST(ScenarioFile, SetOverridesApplyWithTheSameValidation) {
  const Scenario s =
      parse_scenario("[depth]\nk1 = 0.2\n", "base.toml",
                     {"depth.k1=0.3", "depth.controller=smc", "heading.afsmc.b0=[0,0,0,0,0,0]",
                      "simulation.seed=42", "current.model=constant", "current.speed_mps=0.25"});
  const auto& r = s.config_of<afsmc::plants::remus100::Remus100Plant>();
  EXPECT_EQ(r.depth.k1, 0.3);
  EXPECT_EQ(r.depth.laws.controller, "smc");
  EXPECT_EQ(r.heading.laws.get<AfsmcLaw>().b0, std::vector<double>(6, 0.0));
  EXPECT_EQ(s.simulation.seed, 42);
  EXPECT_EQ(r.current.speed_mps, 0.25);
  try {
    (void)parse_scenario("", "base.toml", {"depth.k1=-1"});
    FAIL() << "negative gain accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "--set depth.k1=-1");
    EXPECT_EQ(e.key(), "depth.k1");
  }
  EXPECT_THROW((void)parse_scenario("", "base.toml", {"depth.kk1=1"}), ScenarioError);
  EXPECT_THROW((void)parse_scenario("", "base.toml", {"novalue"}), ScenarioError);
  EXPECT_THROW((void)parse_scenario("", "base.toml", {"depth..k1=1"}), ScenarioError);
  EXPECT_THROW((void)parse_scenario("depth = 1", "base.toml", {"depth.k1=1"}), ScenarioError);
}

TEST(ScenarioFile, DidYouMeanForNearMissKeys) {
  try {
    (void)parse_scenario("[simulation]\ncontrol_priod_s = 0.01\n", "typo.toml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean \"control_period_s\""), std::string::npos)
        << e.what();
    EXPECT_EQ(e.line(), 2);
  }
}

// toml++ 3.3's two known paths to undefined behaviour (upstream #190, #295) are errors here, not
// UB: this test runs in the ASan/UBSan build too.
TEST(ScenarioFile, TomlParserDefectsAreSyntaxErrors) {
  for (const char* text : {"[\n", "a = 1\xc2\xa1", "[depth]\nk1 = 0.2\xc2\xa0\n", "[\xc3\xa9]\n"}) {
    try {
      (void)parse_scenario(text, "defect.toml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.key(), "(syntax)") << e.what();
      EXPECT_EQ(e.file(), "defect.toml");
    }
  }
  // Non-ASCII text where TOML allows it is read.
  const Scenario s = parse_scenario(
      "# \xc3\xa7\nname = \"D\xc3\xa9p\"\ndescription = '''\xc3\xbc'''\n", "ok.toml");
  EXPECT_EQ(s.name, "D\xc3\xa9p");
  EXPECT_EQ(s.description, "\xc3\xbc");
  // --set values go through the same check.
  EXPECT_EQ(parse_scenario("", "set.toml", {"name=caf\xc3\xa9"}).name, "caf\xc3\xa9");
}

TEST(ScenarioFile, MissingFileIsAnErrorNamingIt) {
  try {
    (void)afsmc::io::load_scenario("/no/such/scenario.toml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), "/no/such/scenario.toml");
  }
}

// Each file in tests/data/bad starts with "# expect: LINE KEY".
TEST(ScenarioFile, MalformedFilesAreRejectedAtTheirLineAndKey) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(AFSMC_SOURCE_DIR "/tests/data/bad")) {
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    std::smatch m;
    ASSERT_TRUE(std::regex_match(first, m, std::regex(R"(# expect: (\d+) (\S+))"))) << entry.path();
    const int line = std::stoi(m[1]);
    const std::string key = m[2];
    try {
      (void)afsmc::io::prepare_run(entry.path());  // read, then assembled: the core's checks too
      ADD_FAILURE() << entry.path() << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), entry.path().string()) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_GT(e.column(), 0) << e.what();
    }
    ++files;
  }
  EXPECT_GE(files, 20);
}

// The fixed law's command is in the actuator's scenario unit: degrees for a fin, newtons for the
// cart's force (not a force taken for degrees).
TEST(ScenarioFile, AFixedCommandIsInTheActuatorsUnit) {
  const auto flown = [](const char* file, std::vector<std::string> sets, const char* column) {
    sets.emplace_back("simulation.duration_s=1");
    const auto run = afsmc::io::prepare_run(fs::path(AFSMC_SOURCE_DIR) / "scenarios" / file, sets);
    (void)run->record();
    run->run();
    return run->trajectory().column(column).back();
  };
  EXPECT_DOUBLE_EQ(
      flown("cart-pole.toml", {"cart.controller=fixed", "cart.fixed.command=2"}, "force"), 2.0);
  EXPECT_NEAR(
      flown("paper-nominal.toml", {"depth.controller=fixed", "depth.fixed.command=3"}, "delta_s"),
      3.0 * M_PI / 180.0, 1e-12);
  EXPECT_THROW(
      (void)flown("cart-pole.toml", {"cart.controller=fixed", "cart.fixed.command=1e4"}, "force"),
      afsmc::io::ScenarioError);
}

}  // namespace
