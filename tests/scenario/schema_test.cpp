// The typed schema: one declaration per key drives the reader, --set, the resolved writer, the
// key reference (docs/scenarios.md) and the checks; every rejection names its source and the
// full key path, also when it is the core that rejects the value.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "afsmc_io/scenario_file.hpp"

namespace {

namespace fs = std::filesystem;
using afsmc::Scenario;
using afsmc::io::ScenarioError;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Schema, DocsKeyReferenceIsTheProgramsOwn) {
  const std::string doc = read(fs::path(AFSMC_SOURCE_DIR) / "docs/scenarios.md");
  const std::string begin = "<!-- key-reference:begin -->\n", end = "<!-- key-reference:end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), afsmc::io::schema_markdown())
      << "docs/scenarios.md's key reference has drifted: bash scripts/update-key-reference.sh";
}

// The registry: each plant's id, choice, default configuration and `plant = "NAME"` agree, and a
// scenario naming it reads back as that plant with its own defaults.
TEST(Schema, EveryPlantOfTheRegistryReadsAsItself) {
  ASSERT_EQ(afsmc::kPlantIds.size(), afsmc::Plants::size);
  for (const afsmc::PlantId id : afsmc::kPlantIds) {
    const auto i = static_cast<std::size_t>(id);
    const std::string name(afsmc::kPlants.name(id));
    afsmc::Plants::visit(i, [&](auto plant) {
      using P = decltype(plant);
      EXPECT_EQ(name, P::name);
      EXPECT_EQ(afsmc::plant_id<P>, id);
      EXPECT_TRUE(std::holds_alternative<typename P::Config>(afsmc::default_config(id))) << name;
    });
    const Scenario s = afsmc::io::parse_scenario("plant = \"" + name + "\"\n", "plant.toml");
    EXPECT_EQ(s.plant, id) << name;
    EXPECT_EQ(s.config, afsmc::default_config(id)) << name;
  }
  EXPECT_EQ(Scenario{}.plant, afsmc::kPlantIds.front());
}

TEST(Schema, PlantsKeyReferencesAreTheProgramsOwn) {
  const std::string doc = read(fs::path(AFSMC_SOURCE_DIR) / "docs/plants.md");
  for (std::size_t i = 1; i < afsmc::kPlantIds.size(); ++i) {  // the first: docs/scenarios.md
    const std::string plant(afsmc::kPlants.name(afsmc::kPlantIds[i]));
    const std::string begin = "<!-- key-reference:" + plant + ":begin -->\n",
                      end = "<!-- key-reference:" + plant + ":end -->";
    const auto a = doc.find(begin), b = doc.find(end);
    ASSERT_NE(a, std::string::npos) << plant;
    ASSERT_NE(b, std::string::npos) << plant;
    EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()),
              afsmc::io::schema_markdown(afsmc::kPlantIds[i]))
        << "docs/plants.md's key reference of " << plant
        << " has drifted: bash scripts/update-key-reference.sh";
  }
}

TEST(Schema, AnnotatedTomlIsTheDefaultScenario) {
  const std::string annotated = afsmc::io::schema_toml();
  EXPECT_EQ(afsmc::io::parse_scenario(annotated, "schema.toml"), Scenario{});
  // Conditional keys are listed, commented out, with their condition.
  EXPECT_NE(annotated.find("# speed_mps = 0.0"), std::string::npos);
  EXPECT_NE(annotated.find("only when model = \"constant\""), std::string::npos);
}

ScenarioError rejection(std::string_view text, const std::vector<std::string>& sets = {}) {
  try {
    (void)afsmc::io::assemble(afsmc::io::read_scenario(text, "test.toml", sets));
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << text;
  return {"", 0, 0, "", ""};
}

TEST(Schema, AnOverrideIsNamedAsTheArgumentItIs) {
  // vehicle.u0_mps = 0 is a valid initial state, but depth.surface_u0_mps defaults to it.
  const ScenarioError e = rejection("", {"vehicle.u0_mps=0"});
  EXPECT_EQ(e.file(), "--set vehicle.u0_mps=0");
  EXPECT_EQ(e.key(), "vehicle.u0_mps");
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find("--set vehicle.u0_mps=0: vehicle.u0_mps: must be > 0"),
            std::string::npos)
      << e.what();
  EXPECT_NE(e.message().find("depth.surface_u0_mps"), std::string::npos) << e.what();
  // Given explicitly, the surface's own value is blamed.
  EXPECT_EQ(rejection("", {"vehicle.u0_mps=0", "depth.surface_u0_mps=-1"}).key(),
            "depth.surface_u0_mps");
}

TEST(Schema, AValueInAFileIsNamedAtItsLineAndColumn) {
  const ScenarioError e = rejection("[depth]\nk1 = 0.2\n\n[depth.afsmc]\n  alpha2 = -3\n");
  EXPECT_EQ(e.file(), "test.toml");
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.column(), 12);
  EXPECT_EQ(e.key(), "depth.afsmc.alpha2");
}

TEST(Schema, AConstraintBlamesTheKeyThatBreaksIt) {
  // A run too long because of a tiny step is the step's fault, not the duration's.
  EXPECT_EQ(rejection("", {"simulation.step_s=1e-12", "simulation.control_period_s=1e-12",
                           "simulation.log_period_s=1e-12"})
                .key(),
            "simulation.step_s");
  EXPECT_EQ(rejection("", {"simulation.duration_s=1e9"}).key(), "simulation.duration_s");
  // A log period that is no multiple of Ts is the log period's.
  EXPECT_EQ(rejection("[simulation]\nlog_period_s = 0.015\n").key(), "simulation.log_period_s");
}

TEST(Schema, WhatOnlyTheCoreRejectsIsNamedAtItsSourceToo) {
  // Iyy ≤ 0 passes the schema (any finite override) and fails the plant's own checks.
  const ScenarioError e = rejection("[vehicle.coefficients]\nIyy = -1.0\n");
  EXPECT_EQ(e.key(), "vehicle.coefficients.Iyy");
  EXPECT_EQ(e.line(), 2);
  EXPECT_GT(e.column(), 0);
  // The fin limit is the actuator limit of every law: a fixed command beyond it.
  const ScenarioError f = rejection(
      "[vehicle]\nfin_limit_deg = 10\n[heading]\ncontroller = \"fixed\"\n"
      "[heading.fixed]\ncommand = 12\n");
  EXPECT_EQ(f.key(), "heading.fixed.command");
  EXPECT_EQ(f.line(), 6);
}

TEST(Schema, AKeyOfAnotherConditionSaysWhereItBelongs) {
  const ScenarioError e = rejection("[current]\nmodel = \"none\"\nspeed_mps = 0.5\n");
  EXPECT_EQ(e.key(), "current.speed_mps");
  EXPECT_NE(e.message().find("only when model = \"constant\""), std::string::npos) << e.what();
  const ScenarioError r =
      rejection("[depth]\nreference_m = 5\n[depth.reference]\nkind = \"ramp\"\n");
  EXPECT_EQ(r.key(), "depth.reference_m");
  EXPECT_NE(r.message().find("without a [depth.reference] table"), std::string::npos) << r.what();
}

TEST(Schema, ClosedSetsRejectUnknownNamesWithASuggestion) {
  const ScenarioError e = rejection("[current]\nmodel = \"gaus_markov\"\n");
  EXPECT_EQ(e.key(), "current.model");
  EXPECT_NE(e.message().find("did you mean \"gauss_markov\""), std::string::npos) << e.what();
  const ScenarioError k = rejection("[depth.reference]\nkind = \"shaped\"\n");
  EXPECT_NE(k.message().find("did you mean \"shaped_step\""), std::string::npos) << k.what();
}

TEST(Schema, TextMustBeUtf8) {
  const ScenarioError e = rejection("", {std::string("name=caf\xe9")});
  EXPECT_EQ(e.key(), "name");
  EXPECT_NE(e.message().find("UTF-8"), std::string::npos);
}

TEST(Schema, ReferenceSignalsReadAndRoundTrip) {
  const Scenario s = afsmc::io::parse_scenario(R"(
[depth.reference]
kind = "schedule"
initial_m = 1.0
points_m = [[0.0, 10.0], [150.0, 25.0]]
max_rate_m_s = 0.25
max_accel_m_s2 = 0.02
[heading.reference]
kind = "ramp"
initial_deg = 10
rate_deg_s = -2
start_s = 5
final_deg = -30
)",
                                               "refs.toml");
  const auto& r = s.config_of<afsmc::plants::remus100::Remus100Plant>();
  EXPECT_EQ(r.depth.reference.kind, afsmc::ReferenceKind::schedule);
  ASSERT_EQ(r.depth.reference.points.size(), 2U);
  EXPECT_EQ(r.depth.reference.points[1].second, 25.0);
  EXPECT_EQ(r.heading.reference.ramp_final, -30.0);
  EXPECT_EQ(afsmc::io::parse_scenario(afsmc::io::to_toml(s), "again.toml"), s);
  // Overlapping transitions are named at the reference's key.
  const ScenarioError e = rejection(
      "[depth.reference]\nkind = \"schedule\"\npoints_m = [[0, 10], [10, 20]]\nmax_rate_m_s = "
      "0.1\n");
  EXPECT_EQ(e.key(), "depth.reference.points_m[1]");
  EXPECT_EQ(e.line(), 3);
}

// Every numeric key of the default scenario, with its declared bound.
class NumericKeys final : public afsmc::schema::Visitor {
 public:
  struct Entry {
    std::string path;
    afsmc::schema::Bound bound;
  };
  std::vector<Entry> keys;

  explicit NumericKeys(std::string prefix = {}) : prefix_(std::move(prefix)) {}
  void number(std::string_view key, double&, const afsmc::schema::Key& meta) override {
    if (active_) keys.push_back({path(key), meta.bound});
  }
  void integer(std::string_view, std::int64_t&, std::int64_t, std::int64_t,
               const afsmc::schema::Key&) override {}
  void boolean(std::string_view, bool&, const afsmc::schema::Key&) override {}
  void text(std::string_view, std::string&, const afsmc::schema::Key&) override {}
  void choice(std::string_view, std::size_t&, std::span<const afsmc::schema::Choice>,
              const afsmc::schema::Key&) override {}
  void numbers(std::string_view, std::vector<double>&, const afsmc::schema::Key&) override {}
  void pairs(std::string_view, std::vector<std::pair<double, double>>&, const afsmc::schema::Bound&,
             const afsmc::schema::Key&) override {}
  void named_numbers(std::string_view, std::vector<std::pair<std::string, double>>&,
                     std::span<const std::string_view>, std::string_view,
                     const afsmc::schema::Key&) override {}
  void table(std::string_view key, std::string_view, const Body& body) override {
    NumericKeys sub(path(key));
    sub.active_ = active_;
    body(sub);
    keys.insert(keys.end(), sub.keys.begin(), sub.keys.end());
  }
  void optional_table(std::string_view key, bool& present, std::string_view,
                      const Body& body) override {
    if (present) table(key, "", body);
  }
  void when(bool active, std::string_view, const std::function<void()>& body) override {
    const bool outer = active_;
    active_ = outer && active;
    body();
    active_ = outer;
  }
  void check(bool, std::string_view, std::string_view) override {}

 private:
  [[nodiscard]] std::string path(std::string_view key) const {
    return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
  }
  std::string prefix_;
  bool active_ = true;
};

// Every declared bound is enforced: a value just outside it is rejected, naming the key. And the
// schema is no looser than the core: a value just inside it is accepted by the core too, or the
// rejection names a key of the scenario (so a user is never told "u_max" for
// "vehicle.fin_limit_deg"). For
// every plant of the registry, each channel flown by every built-in law in turn (the keys
// active for that law: its own table included).
TEST(Schema, EveryDeclaredBoundIsEnforcedAndAgreesWithTheCoreForEveryPlantAndLaw) {
  int outside = 0, inside = 0;
  for (const afsmc::PlantId plant : afsmc::kPlantIds) {
    const std::string plant_set = fmt::format("plant={}", afsmc::kPlants.name(plant));
    std::vector<std::string> channels;
    {
      const auto run =
          afsmc::io::assemble(afsmc::io::read_scenario("", "bounds.toml", {plant_set}));
      for (std::size_t c = 0; c < run->channel_count(); ++c)
        channels.push_back(run->channel(c).name);
    }
    for (const std::string_view law : afsmc::BuiltinLaws::names) {
      std::vector<std::string> base{plant_set};
      for (const std::string& c : channels)
        base.push_back(fmt::format("{}.controller={}", c, law));
      SCOPED_TRACE(fmt::format("{}", fmt::join(base, " ")));
      Scenario s = afsmc::io::read_scenario("", "bounds.toml", base).scenario;
      NumericKeys collect;
      describe(collect, s);
      ASSERT_GT(collect.keys.size(), 10U);
      for (const auto& [path, bound] : collect.keys) {
        const auto with = [&, &key = path](double v) {
          std::vector<std::string> sets = base;
          sets.push_back(key + "=" + afsmc::schema::shortest(v));
          return sets;
        };
        for (const double lo_or_hi : {bound.lo, bound.hi}) {
          if (!std::isfinite(lo_or_hi)) continue;
          const bool lower = lo_or_hi == bound.lo;
          const double step = std::max(1e-3, 1e-3 * std::abs(lo_or_hi));
          const double out = bound.admits(lo_or_hi) ? lo_or_hi + (lower ? -step : step) : lo_or_hi;
          try {
            (void)afsmc::io::read_scenario("", "bounds.toml", with(out));
            ADD_FAILURE() << path << " = " << out << " accepted outside its bound";
          } catch (const ScenarioError& e) {
            EXPECT_EQ(e.key(), path) << e.what();
            ++outside;
          }
          const double in = bound.admits(lo_or_hi) ? lo_or_hi : lo_or_hi + (lower ? step : -step);
          try {
            (void)afsmc::io::assemble(afsmc::io::read_scenario("", "bounds.toml", with(in)));
          } catch (const ScenarioError& e) {
            // Blamed on the key, or on the key it contradicts (the ball must start on the beam:
            // r0_m when beam_length_m shrinks), never on a name the scenario does not have.
            const bool declared = e.key().rfind(path, 0) == 0 ||
                                  std::any_of(collect.keys.begin(), collect.keys.end(),
                                              [&](const auto& k) { return k.path == e.key(); });
            EXPECT_TRUE(declared) << path << " = " << in << ": " << e.what();
          }
          ++inside;
        }
      }
    }
  }
  EXPECT_GT(outside, 300);
  EXPECT_GT(inside, 300);
}

}  // namespace
