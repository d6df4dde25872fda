// Issue 22, "Nothing lost": bad input gets an error naming the file, line, column and full key
// path (FILE:LINE:COLUMN: KEY: …), or the override (--set KEY=VALUE: KEY: …) — never a crash, a
// silent default or the wrong key. Values usable in their unit but not once converted, rejections
// of the core blamed on the value that makes them, overrides that are not one TOML value, runs
// shorter than a control period, duplicate keys, and a long list given by --set.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "afsmc/scenario.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace {

namespace fs = std::filesystem;
using afsmc::io::ScenarioError;

const fs::path kScenarios = fs::path(AFSMC_SOURCE_DIR) / "scenarios";
const fs::path kPaper = kScenarios / "paper-nominal.toml";
const fs::path kCartPole = kScenarios / "cart-pole.toml";

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

//! The ScenarioError `f` throws (FAIL if it throws none).
ScenarioError error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return {"(accepted)", 0, 0, "(none)", ""};
}

//! Read and assembled: the reader's checks and the core's.
ScenarioError prepared(const fs::path& file, const std::vector<std::string>& overrides) {
  return error_of([&] { (void)afsmc::io::prepare_run(file, overrides); });
}
ScenarioError assembled(const std::string& text, const std::string& source,
                        const std::vector<std::string>& overrides = {}) {
  return error_of(
      [&] { (void)afsmc::io::assemble(afsmc::io::read_scenario(text, source, overrides)); });
}

// --- 1. Values that are finite in their unit but not once converted -----------------------------

TEST(BadInput, ADegreeValueThatOverflowsInRadiansNamesItsKeyAndSaysSo) {
  const ScenarioError set = prepared(kPaper, {"vehicle.psi0_deg=1e308"});
  EXPECT_EQ(set.file(), "--set vehicle.psi0_deg=1e308") << set.what();
  EXPECT_EQ(set.key(), "vehicle.psi0_deg") << set.what();  // not the core's "y0"
  EXPECT_TRUE(contains(set.message(), "radians")) << set.what();
  EXPECT_TRUE(contains(set.message(), "overflows")) << set.what();
  // In a file: at its line and column.
  const ScenarioError file = assembled("[vehicle]\npsi0_deg = 1e308\n", "psi.toml");
  EXPECT_EQ(file.file(), "psi.toml");
  EXPECT_EQ(file.line(), 2) << file.what();
  EXPECT_GT(file.column(), 0) << file.what();
  EXPECT_EQ(file.key(), "vehicle.psi0_deg") << file.what();
  // The largest magnitude the message states is accepted.
  EXPECT_NO_THROW((void)afsmc::io::parse_scenario("[vehicle]\npsi0_deg = 5e307\n", "ok.toml"));
}

TEST(BadInput, APositiveDegreeValueThatIsZeroInRadiansSaysItUnderflows) {
  const ScenarioError e = prepared(kPaper, {"vehicle.fin_limit_deg=5e-324"});
  EXPECT_EQ(e.file(), "--set vehicle.fin_limit_deg=5e-324") << e.what();
  EXPECT_EQ(e.key(), "vehicle.fin_limit_deg") << e.what();
  // It is > 0 in degrees: the message says what is wrong with it, not "must be > 0".
  EXPECT_TRUE(contains(e.message(), "0 in radians")) << e.what();
  EXPECT_FALSE(contains(e.message(), "must be > 0")) << e.what();
  // The same for an element of a list in degrees (a heading profile's values).
  const ScenarioError element = assembled(
      "[heading.reference]\nkind = \"profile\"\npoints_deg = [[0, 1], [10, 1e308]]\n", "p.toml");
  EXPECT_EQ(element.key(), "heading.reference.points_deg[1][1]") << element.what();
  EXPECT_EQ(element.line(), 3) << element.what();
}

TEST(BadInput, ASurgeSpeedTheNominalModelsCannotTakeIsBlamedOnItNotOnTheCoefficients) {
  const ScenarioError e = prepared(kPaper, {"vehicle.u0_mps=1e308"});
  EXPECT_EQ(e.file(), "--set vehicle.u0_mps=1e308") << e.what();
  EXPECT_EQ(e.key(), "vehicle.u0_mps") << e.what();
  EXPECT_TRUE(contains(e.message(), "cannot be assembled")) << e.what();
  // The same value in a file that gives no coefficient: at the key's line, not at [vehicle].
  const ScenarioError file = assembled("[vehicle]\nphi0_deg = 5\nu0_mps = 1e308\n", "u0.toml");
  EXPECT_EQ(file.key(), "vehicle.u0_mps") << file.what();
  EXPECT_EQ(file.line(), 3) << file.what();
  EXPECT_GT(file.column(), 0) << file.what();
}

TEST(BadInput, ACartPoleOverrideThatFlipsTheControlDirectionNamesTheOverride) {
  const std::string flip = "cart_pole.pole_half_length_m=1e308";
  const ScenarioError e = prepared(kCartPole, {flip});
  EXPECT_EQ(e.file(), "--set " + flip) << e.what();
  EXPECT_EQ(e.key(), "cart_pole.pole_half_length_m") << e.what();
  EXPECT_TRUE(contains(e.message(), "cart.afsmc.direction")) << e.what();  // what it breaks
  // Without the direction in the file: the key the core names is not in it, and it says so.
  std::string text = text_of(kCartPole);
  const auto at = text.find("\ndirection = ");
  ASSERT_NE(at, std::string::npos);
  text.erase(at + 1, text.find('\n', at + 1) - at);
  ASSERT_FALSE(contains(text, "\ndirection"));
  const ScenarioError without = assembled(text, "cart-pole.toml", {flip});
  EXPECT_EQ(without.file(), "--set " + flip) << without.what();
  EXPECT_EQ(without.key(), "cart_pole.pole_half_length_m") << without.what();
  EXPECT_TRUE(contains(without.message(), "cart.afsmc.direction (at its default)"))
      << without.what();
  // In a file alone, at the pole's line.
  const ScenarioError file =
      assembled("plant = \"cart_pole\"\n[cart_pole]\npole_half_length_m = 1e308\n", "pole.toml");
  EXPECT_EQ(file.key(), "cart_pole.pole_half_length_m") << file.what();
  EXPECT_EQ(file.line(), 3) << file.what();
}

TEST(BadInput, AProductOfTwoKeysThatUnderflowsIsBlamedOnTheKeyGiven) {
  // true_mass_factor × pole_mass_kg = 0: the core rejects the mass, the file's 0.1 is not at fault.
  const ScenarioError e = prepared(kCartPole, {"cart_pole.true_mass_factor=5e-324"});
  EXPECT_EQ(e.file(), "--set cart_pole.true_mass_factor=5e-324") << e.what();
  EXPECT_EQ(e.key(), "cart_pole.true_mass_factor") << e.what();
}

TEST(BadInput, TheCoreRejectingAKeyGivenWhereItIsGivenIsStillReportedThere) {
  // A key the scenario gives, wrong in itself: at its own position, message unchanged.
  const ScenarioError e = assembled("[vehicle]\nu0_mps = 1.5\n[vehicle.coefficients]\nm = -30\n",
                                    "mass.toml", {"depth.k1=0.2"});
  EXPECT_EQ(e.file(), "mass.toml") << e.what();
  EXPECT_EQ(e.key(), "vehicle.coefficients.m") << e.what();
  EXPECT_EQ(e.line(), 4) << e.what();
  EXPECT_FALSE(contains(e.message(), "cannot be assembled")) << e.what();
}

// --- 2. Overrides
// ----------------------------------------------------------------------------------

TEST(BadInput, AnUnknownTableAnOverrideMakesNamesTheOverride) {
  const ScenarioError deep = prepared(kPaper, {"a.b.c.d.e=1"});
  EXPECT_EQ(deep.file(), "--set a.b.c.d.e=1") << deep.what();
  EXPECT_EQ(deep.key(), "a") << deep.what();
  const ScenarioError plant = prepared(kPaper, {"depth.k1=0.2", "cart_pole.cart_mass_kg=1"});
  EXPECT_EQ(plant.file(), "--set cart_pole.cart_mass_kg=1") << plant.what();
  EXPECT_EQ(plant.key(), "cart_pole") << plant.what();
  EXPECT_TRUE(contains(plant.message(), "plant = \"cart_pole\"")) << plant.what();
  // A table of the file's stays the file's.
  const ScenarioError file = assembled("[a]\nb = 1\n", "a.toml", {"depth.k1=0.2"});
  EXPECT_EQ(file.file(), "a.toml") << file.what();
  EXPECT_EQ(file.line(), 1) << file.what();
}

TEST(BadInput, AnOverrideWithALineBreakIsRefusedNotCut) {
  for (const std::string o : {"depth.k1=0.2\nfoo = 1", "depth.k1=0.2\nfoo", "depth.k1=0.2\r\n"}) {
    const ScenarioError e = prepared(kPaper, {o});
    EXPECT_TRUE(e.file().starts_with("--set depth.k1=0.2\\")) << e.what();  // escaped, one line
    EXPECT_FALSE(contains(e.what(), "\n")) << e.what();
    EXPECT_EQ(e.key(), "depth.k1") << e.what();
    EXPECT_TRUE(contains(e.message(), "line break")) << e.what();
  }
}

TEST(BadInput, AnOverrideThatIsNotTomlIsAnErrorExceptPlainTextForAStringKey) {
  const std::vector<std::pair<std::string, std::string>> refused{
      {"depth.k1=abc", "depth.k1"},
      {"depth.k1=", "depth.k1"},
      {"simulation.seed=1x", "simulation.seed"},
      {"depth.afsmc.freeze_on_saturation=yes", "depth.afsmc.freeze_on_saturation"},
      {"depth.afsmc.b0=[0, 0, abc]", "depth.afsmc.b0"},
      {"vehicle.coefficients.B=heavy", "vehicle.coefficients.B"},
      {"name=\"unclosed", "name"},
      {"name='a' b", "name"},
      {"name= padded", "name"},
      {"depth.controller=\"smc", "depth.controller"},
  };
  for (const auto& [o, key] : refused) {
    const ScenarioError e = prepared(kPaper, {o});
    EXPECT_EQ(e.file(), "--set " + o) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_FALSE(contains(e.message(), "got a string")) << e.what();  // the user gave no string
  }
  // Plain text for a string key is that string (documented in scenario_file.hpp).
  const afsmc::Scenario s = afsmc::io::parse_scenario(
      "", "plain.toml", {"name=foo bar", "depth.controller=smc", "description=caf\xc3\xa9"});
  EXPECT_EQ(s.name, "foo bar");
  EXPECT_EQ(s.config_of<afsmc::plants::remus100::Remus100Plant>().depth.laws.controller, "smc");
  EXPECT_EQ(s.description, "caf\xc3\xa9");
  // A TOML string keeps its quotes out, and a later override replaces the text of an earlier one.
  EXPECT_EQ(afsmc::io::parse_scenario("", "q.toml", {"name=\"a b\""}).name, "a b");
  EXPECT_EQ(afsmc::io::parse_scenario("", "q.toml", {"depth.k1=abc", "depth.k1=0.3"})
                .config_of<afsmc::plants::remus100::Remus100Plant>()
                .depth.k1,
            0.3);
}

// --- 4. A run shorter than one control period ------------------------------------------------

TEST(BadInput, ARunShorterThanItsControlPeriodIsRefusedAtTheDuration) {
  const ScenarioError file = assembled("[simulation]\nduration_s = 0.004\n", "short.toml");
  EXPECT_EQ(file.key(), "simulation.duration_s") << file.what();
  EXPECT_EQ(file.line(), 2) << file.what();
  EXPECT_GT(file.column(), 0) << file.what();
  EXPECT_TRUE(contains(file.message(), "control_period_s")) << file.what();
  const ScenarioError set =
      prepared(kPaper, {"simulation.step_s=0.01", "simulation.duration_s=0.001"});
  EXPECT_EQ(set.file(), "--set simulation.duration_s=0.001") << set.what();
  EXPECT_EQ(set.key(), "simulation.duration_s") << set.what();
  // A control period longer than the run, the duration at its default: at the duration's table.
  const ScenarioError period = assembled(
      "[simulation]\nduration_s = 1\nstep_s = 0.5\ncontrol_period_s = 2\nlog_period_s = 2\n",
      "period.toml");
  EXPECT_EQ(period.key(), "simulation.duration_s") << period.what();
  EXPECT_EQ(period.line(), 2) << period.what();
  // One control period is a run: it flies it and finishes.
  const auto run = afsmc::io::assemble(afsmc::io::read_scenario(
      "[simulation]\nduration_s = 0.01\nlog_period_s = 0.01\n", "one.toml"));
  run->run();
  EXPECT_EQ(run->status().code, afsmc::sim::RunStatus::Code::finished);
  EXPECT_GE(run->status().t, 0.01 - 1e-12);
}

// --- 5. A long list given by --set --------------------------------------------------------------

// A profile of `n` points [i, i mod 7 + 0.5], as TOML.
std::string points(int n) {
  std::string list = "[";
  for (int i = 0; i < n; ++i)
    list += (i == 0 ? "[" : ", [") + std::to_string(i) + ", " + std::to_string(i % 7) + ".5]";
  return list + "]";
}

// Before: quadratic (each element's source copied the whole "--set …" text; 20 000 points 60 s).
// The time is measured by timing_sim's BM_ReadListOverride (200 000 points: 0.42 s in Release).
TEST(BadInput, ALongListOverrideIsReadWhole) {
  constexpr int kPoints = 20000;
  const std::string o = "depth.reference.points_m=" + points(kPoints);
  const std::string base = "[depth.reference]\nkind = \"profile\"\n";
  const afsmc::io::ReadScenario r = afsmc::io::read_scenario(base, "profile.toml", {o});
  const auto& p =
      r.scenario.config_of<afsmc::plants::remus100::Remus100Plant>().depth.reference.points;
  ASSERT_EQ(p.size(), static_cast<std::size_t>(kPoints));
  EXPECT_EQ(p[12345], std::make_pair(12345.0, 12345 % 7 + 0.5));
  EXPECT_EQ(p.back(), std::make_pair(kPoints - 1.0, (kPoints - 1) % 7 + 0.5));
}

TEST(BadInput, AnErrorInALongOverrideNamesItShortenedAndTheElement) {
  const std::string base = "[depth.reference]\nkind = \"profile\"\n";
  std::string list = points(1000);
  list.replace(list.rfind(", 3.5]"), 6, ", \"x\"]");
  const std::string o = "depth.reference.points_m=" + list;
  const ScenarioError e =
      error_of([&] { (void)afsmc::io::read_scenario(base, "profile.toml", {o}); });
  EXPECT_TRUE(e.file().starts_with("--set depth.reference.points_m=[[0, 0.5], [1, 1.5]"))
      << e.file();
  EXPECT_LT(e.file().size(), 200U) << e.file();
  EXPECT_TRUE(contains(e.file(), std::to_string(o.size()) + " characters")) << e.file();
  EXPECT_TRUE(e.key().starts_with("depth.reference.points_m[")) << e.key();
  EXPECT_TRUE(e.key().ends_with("][1]")) << e.key();
  EXPECT_EQ(e.line(), 0);
  // The same list in the file: the same points, read from the file.
  const std::string good = points(1000);
  EXPECT_EQ(afsmc::io::parse_scenario(base + "points_m = " + good + "\n", "file.toml")
                .config_of<afsmc::plants::remus100::Remus100Plant>()
                .depth.reference.points,
            afsmc::io::parse_scenario(base, "profile.toml", {"depth.reference.points_m=" + good})
                .config_of<afsmc::plants::remus100::Remus100Plant>()
                .depth.reference.points);
}

// --- 6. Duplicate keys --------------------------------------------------------------------------

TEST(BadInput, ADuplicateKeyIsNamedByItsFullPathAtItsLine) {
  const std::vector<std::tuple<std::string, int, std::string>> cases{
      {"[depth]\nk1 = 1\nk1 = 2\n", 3, "depth.k1"},
      {"depth.k1 = 1\ndepth.k1 = 2\n", 2, "depth.k1"},
      {"[depth]\nk1 = 1\n[heading]\nlambda = 1\n[depth]\nk2 = 2\n", 5, "depth"},
      {"[depth . afsmc]\nalpha1 = 1\nalpha1 = 2\n", 3, "depth.afsmc.alpha1"},
      {"[depth]\nafsmc = {alpha1 = 1, alpha1 = 2}\n", 2, "depth.afsmc.alpha1"},
      {"description = \"\"\"\n[vehicle]\n\"\"\"\n[depth]\nk1 = 1\nk1 = 2\n", 6, "depth.k1"},
      {"[heading]\nlambda = 1\nc = [\n  [0, 1]\n]\nlambda = 2\n", 6, "heading.lambda"},
  };
  for (const auto& [text, line, key] : cases) {
    const std::string& toml = text;  // a lambda captures a variable, not a structured binding
    const ScenarioError e = error_of([&] { (void)afsmc::io::parse_scenario(toml, "dup.toml"); });
    EXPECT_EQ(e.file(), "dup.toml") << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_GT(e.column(), 0) << e.what();
    EXPECT_EQ(e.key(), key) << text << " → " << e.what();
    EXPECT_TRUE(contains(e.message(), "defined twice")) << e.what();
  }
  // Other syntax errors stay "(syntax)".
  EXPECT_EQ(error_of([] { (void)afsmc::io::parse_scenario("[depth\n", "s.toml"); }).key(),
            "(syntax)");
}

}  // namespace
