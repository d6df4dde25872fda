// Every shipped scenario is a regression test: it is run and its metrics are compared with the
// summary stored in plants/PLANT/regression/NAME.txt (relative tolerance 1e-9, absolute 1e-12: the
// same binary is bit-reproducible; the tolerance absorbs compiler differences between the Release
// and the sanitizer builds). The paper and robust cases must also pass the acceptance of the
// paper reproduction. Refresh one stored summary, after a deliberate change, with
//   AFSMC_UPDATE_REGRESSION=NAME build/bin/output_tests --gtest_filter='*ShippedScenarios*'
// (NAME: the scenario's file name without .toml): it prints what changed, key by key. The
// acceptance verdict is part of the summary (`acceptance.passed`, 1 or 0: a scenario may be
// shipped to show a failure, as servo-lag.toml is) and an update never flips it: a verdict that
// changes must be edited in the stored file by hand, deliberately.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <span>
#include <sstream>
#include <type_traits>
#include <variant>

#include "afsmc/surface/chain_surface.hpp"
#include "afsmc_io/acceptance.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace {

namespace fs = std::filesystem;

std::map<std::string, double> summary(const afsmc::sim::Run& sim) {
  std::map<std::string, double> m;
  const auto add = [&](const std::string& prefix, const afsmc::ChannelMetricsResult& r) {
    m[prefix + "iae"] = r.iae;
    m[prefix + "itae"] = r.itae;
    m[prefix + "settling_time"] = r.settling_time;
    m[prefix + "steady_state_error"] = r.steady_state_error;
    m[prefix + "control_effort"] = r.control_effort;
    m[prefix + "total_variation_rate"] = r.total_variation_rate;
    m[prefix + "saturation_fraction"] = r.saturation_fraction;
  };
  std::vector<std::string> finals;
  for (std::size_t c = 0; c < sim.channel_count(); ++c) {
    add(sim.channel(c).name + ".", sim.metrics(c));
    finals.push_back(sim.channel(c).output);
  }
  // The last logged row is the final state.
  for (const char* c : {"x", "y"})
    if (sim.trajectory().has(c)) finals.emplace_back(c);
  for (const std::string& c : finals)
    m["final." + c] = sim.trajectory().column(c).back();
  m["end_time"] = sim.status().t;
  const afsmc::sim::Acceptance a = afsmc::io::evaluate_acceptance(sim);
  m["acceptance.passed"] = a.passed() ? 1.0 : 0.0;
  for (const auto& c : a.channels) {
    m["acceptance." + c.name + ".held_from_s"] = c.held_from_s;
    m["acceptance." + c.name + ".judged_from_s"] = c.judged_from_s;
  }
  return m;
}

//! The shipped scenarios, scenarios/NAME.toml, by NAME in order: every one is a case.
std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(AFSMC_SOURCE_DIR) / "scenarios"))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

//! A test name for scenario NAME: '-' as '_'.
std::string case_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

//! Where the summary of scenarios/NAME.toml is stored: in its plant's folder,
//! plants/PLANT/regression/NAME.txt.
fs::path stored_summary(const std::string& name) {
  const afsmc::Scenario s =
      afsmc::io::load_scenario(fs::path(AFSMC_SOURCE_DIR) / "scenarios" / (name + ".toml"));
  return fs::path(AFSMC_SOURCE_DIR) / "plants" / std::string(afsmc::kPlants.name(s.plant)) /
         "regression" / (name + ".txt");
}

class ShippedScenarios : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenarios, MatchStoredSummaryAndAcceptance) {
  const fs::path file = fs::path(AFSMC_SOURCE_DIR) / "scenarios" / (GetParam() + ".toml");
  const auto sim = afsmc::io::prepare_run(file);
  (void)sim->record();
  sim->run();
  ASSERT_EQ(sim->status().code, afsmc::sim::RunStatus::Code::finished) << sim->status().reason;
  const auto got = summary(*sim);

  const fs::path stored = stored_summary(GetParam());
  std::map<std::string, double> want;
  if (std::ifstream in(stored); in.good()) {
    for (std::string line; std::getline(in, line);) {
      std::istringstream ss(line);
      std::string key, eq, value;
      ss >> key >> eq >> value;
      want[key] = value == "nan" ? std::nan("") : std::stod(value);
    }
  }
  // A deliberate change: one scenario's summary rewritten at a time, the change printed, and
  // the acceptance still required.
  if (const char* update = std::getenv("AFSMC_UPDATE_REGRESSION");
      update != nullptr && GetParam() == update) {
    std::ostringstream diff;
    diff.precision(17);
    for (const auto& [k, v] : got) {
      const auto old = want.find(k);
      if (old == want.end())
        diff << "+ " << k << " = " << v << '\n';
      else if (!(old->second == v || (std::isnan(old->second) && std::isnan(v))))
        diff << "~ " << k << " = " << old->second << " -> " << v << '\n';
    }
    for (const auto& [k, v] : want)
      if (!got.contains(k)) diff << "- " << k << " = " << v << '\n';
    std::ofstream out(stored);
    out.precision(17);
    for (const auto& [k, v] : got)
      out << k << " = " << v << '\n';
    std::cout << "wrote " << stored << (diff.str().empty() ? " (unchanged)\n" : ":\n")
              << diff.str();
    if (const auto old = want.find("acceptance.passed"); old != want.end()) {
      EXPECT_EQ(got.at("acceptance.passed"), old->second)
          << GetParam() << ": the acceptance verdict changed; summary written, but look again "
          << "(and edit acceptance.passed in " << stored << " if the change is meant)";
    }
    return;
  }
  ASSERT_FALSE(want.empty()) << "no stored summary " << stored;
  ASSERT_EQ(want.size(), got.size());
  for (const auto& [key, expected] : want) {
    const double actual = got.at(key);
    if (std::isnan(expected)) {
      EXPECT_TRUE(std::isnan(actual)) << key;
    } else {
      EXPECT_NEAR(actual, expected, 1e-12 + 1e-9 * std::abs(expected)) << key;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedScenarios, ::testing::ValuesIn(shipped_scenarios()),
                         case_name);

TEST(ShippedScenarios, EveryScenarioFileIsCovered) {
  const std::vector<std::string> names = shipped_scenarios();
  for (const std::string& name : names)
    EXPECT_TRUE(fs::exists(stored_summary(name)))
        << "scenarios/" << name << ".toml has no stored summary " << stored_summary(name);
  EXPECT_GE(names.size(), 13U);  // the 13 of 2026-12-22: a directory read wrong fails
}

}  // namespace

namespace {

// docs/design.md §5.3: the values the paper does not give must not be fragile. One at a time, each
// chosen value is halved or doubled (or Ts raised 5×) on the robust disturbed case; the
// acceptance must still hold.
class RobustPresetSweep : public ::testing::TestWithParam<std::string> {};

TEST_P(RobustPresetSweep, AcceptanceHolds) {
  const fs::path file = fs::path(AFSMC_SOURCE_DIR) / "scenarios/robust-disturbed.toml";
  const auto sim = afsmc::io::prepare_run(file, {GetParam()});
  (void)sim->record();
  sim->run();
  ASSERT_EQ(sim->status().code, afsmc::sim::RunStatus::Code::finished) << sim->status().reason;
  const auto a = afsmc::io::evaluate_acceptance(*sim);
  EXPECT_TRUE(a.passed()) << GetParam() << ": final depth error " << a.channel("depth").final_error
                          << " m, heading error " << a.channel("heading").final_error << " deg";
}

INSTANTIATE_TEST_SUITE_P(OneAtATime, RobustPresetSweep,
                         ::testing::Values("depth.k1=0.075", "depth.k1=0.3", "depth.k2=0.5",
                                           "depth.k2=2.0", "heading.lambda=0.5",
                                           "heading.lambda=2.0", "simulation.control_period_s=0.05",
                                           "depth.afsmc.s_max=0.5", "depth.afsmc.s_max=2.0",
                                           "heading.afsmc.s_max=2.0", "depth.integral_gain=0.01",
                                           "depth.integral_gain=0.04",
                                           "depth.afsmc.boundary_layer=0.1",
                                           "heading.afsmc.boundary_layer=0.025",
                                           "simulation.seed=2", "simulation.seed=3"));

}  // namespace

namespace {

// On each chain benchmark the control direction d = sgn(∂ṡ/∂u) of the nominal model, evaluated
// at every logged state of the shipped run, is the one the scenario's AFSMC flies with (Eq. (32)).
class ChainDirection : public ::testing::TestWithParam<std::string> {};

//! The shipped scenarios of chain plants (a nominal_chain to evaluate the direction on).
std::vector<std::string> chain_scenarios() {
  std::vector<std::string> names;
  for (const std::string& name : shipped_scenarios()) {
    try {
      const afsmc::Scenario s =
          afsmc::io::load_scenario(fs::path(AFSMC_SOURCE_DIR) / "scenarios" / (name + ".toml"));
      if (std::visit(
              [](const auto& c) {
                return requires {
                  nominal_chain(c);
                };
              },
              s.config))
        names.push_back(name);
    } catch (const std::exception&) {
      names.push_back(name);  // a scenario that does not read fails its case, not the listing
    }
  }
  return names;
}

TEST_P(ChainDirection, HoldsOverTheFlownStates) {
  const fs::path file = fs::path(AFSMC_SOURCE_DIR) / "scenarios" / (GetParam() + ".toml");
  const afsmc::Scenario scenario = afsmc::io::load_scenario(file);
  const auto sim = afsmc::io::prepare_run(file);
  (void)sim->record();
  sim->run();
  ASSERT_EQ(sim->status().code, afsmc::sim::RunStatus::Code::finished);
  const auto& log = sim->trajectory();
  std::visit(
      [&](const auto& plant) {
        if constexpr (requires { nominal_chain(plant); }) {
          const auto model = nominal_chain(plant);
          using Model = decltype(model);
          const afsmc::chain::ChainChannelConfig& channel = chain_channel(plant);
          const afsmc::ChainSurface<std::remove_const_t<Model>> surface(
              model, afsmc::chain::surface_gains(channel));
          const double d = channel.laws.template get<afsmc::AfsmcLaw>().direction;
          std::array<std::span<const double>, Model::N> columns;
          for (int i = 0; i < Model::N; ++i)
            columns[i] = log.column(Model::state_columns[i]);
          const auto reference = log.column(sim->channel(0).reference);
          std::size_t checked = 0;
          for (std::size_t k = 0; k < reference.size(); ++k) {
            std::array<double, Model::N> q;
            for (int i = 0; i < Model::N; ++i)
              q[i] = columns[i][k];
            const double gain = surface.evaluate(q, {reference[k], 0.0, 0.0}).gain;
            EXPECT_GT(d * gain, 0.0) << "row " << k;
            ++checked;
          }
          EXPECT_GT(checked, 100U);
        } else {
          ADD_FAILURE() << GetParam() << " is not a chain plant";
        }
      },
      scenario.config);
}

INSTANTIATE_TEST_SUITE_P(Chains, ChainDirection, ::testing::ValuesIn(chain_scenarios()), case_name);

TEST(ChainDirection, EveryChainPlantHasAShippedScenario) {
  EXPECT_GE(chain_scenarios().size(), 6U);  // ball and beam, cart–pole, TORA, each twice
}

}  // namespace
