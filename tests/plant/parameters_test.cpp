// Coefficient overrides by name (remus100_parameters.hpp): every field is reachable, an override
// changes the plant, an unknown name is rejected with the name and a did-you-mean suggestion.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "plants/remus100/remus100.hpp"
#include "plants/remus100/remus100_parameters.hpp"

namespace {

using afsmc::plants::remus100::FinVector;
using afsmc::plants::remus100::Remus100;
using afsmc::plants::remus100::Remus100Coefficients;
using afsmc::plants::remus100::State;
using afsmc::plants::remus100::StateIndex;

TEST(CoefficientOverride, EveryFieldIsReachableByName) {
  for (const auto& field : afsmc::plants::remus100::kRemus100Fields) {
    Remus100Coefficients c;
    const double original = c.*(field.member);
    EXPECT_EQ(afsmc::plants::remus100::get_coefficient(c, field.name), original) << field.name;
    afsmc::plants::remus100::set_coefficient(c, field.name, original + 1.25);
    EXPECT_EQ(c.*(field.member), original + 1.25) << field.name;
    EXPECT_EQ(afsmc::plants::remus100::find_coefficient(field.name), &field);
  }
}

TEST(CoefficientOverride, ChangesTheDerivative) {
  State x = State::Zero();
  x[StateIndex::u] = 1.5;
  x[StateIndex::w] = 0.1;
  const State nominal = Remus100().derivative(x, FinVector::Zero());
  Remus100Coefficients c;
  afsmc::plants::remus100::set_coefficient(c, "Muw", 0.0);  // no Munk moment
  const State changed = Remus100(c).derivative(x, FinVector::Zero());
  EXPECT_NE(changed[StateIndex::q], nominal[StateIndex::q]);
  EXPECT_LT(changed[StateIndex::q], nominal[StateIndex::q]);  // Muw·u·w > 0 was pitching it up
  // The buoyancy: B = 308 N (Table A.1) rises faster than the canonical 306 N.
  Remus100Coefficients buoyant;
  afsmc::plants::remus100::set_coefficient(buoyant, "B", 308.0);
  EXPECT_LT(Remus100(buoyant).derivative(x, FinVector::Zero())[StateIndex::w],
            nominal[StateIndex::w]);
}

TEST(CoefficientOverride, UnknownNameIsRejectedWithASuggestion) {
  Remus100Coefficients c;
  try {
    afsmc::plants::remus100::set_coefficient(c, "Zuud", 1.0);
    ADD_FAILURE() << "an unknown coefficient was accepted";
  } catch (const afsmc::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "Zuud");
    const std::string message = e.what();
    EXPECT_NE(message.find("Zuud:"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean \"Zuuds\""), std::string::npos) << message;
  }
  try {
    (void)afsmc::plants::remus100::get_coefficient(c, "xuu");  // names are case-sensitive
    ADD_FAILURE() << "a wrongly cased coefficient was accepted";
  } catch (const afsmc::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean \"Xuu\""), std::string::npos) << e.what();
  }
  try {
    afsmc::plants::remus100::set_coefficient(c, "propeller_thrust_newtons", 1.0);
    ADD_FAILURE() << "an unknown coefficient was accepted";
  } catch (const afsmc::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "propeller_thrust_newtons");
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
  EXPECT_EQ(c.Zuuds, Remus100Coefficients{}.Zuuds);  // nothing changed
}

TEST(CoefficientOverride, NonFiniteValueIsRejected) {
  Remus100Coefficients c;
  try {
    afsmc::plants::remus100::set_coefficient(c, "Xprop", std::nan(""));
    ADD_FAILURE() << "NaN was accepted";
  } catch (const afsmc::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "Xprop");
  }
  EXPECT_EQ(c.Xprop, 3.86);
}

TEST(CoefficientOverride, EditDistance) {
  EXPECT_EQ(afsmc::edit_distance("Zuud", "Zuuds"), 1U);
  EXPECT_EQ(afsmc::edit_distance("kitten", "sitting"), 3U);
  EXPECT_EQ(afsmc::edit_distance("", "Xuu"), 3U);
  EXPECT_EQ(afsmc::edit_distance("XUU", "Xuu"), 0U);
  EXPECT_EQ(
      afsmc::did_you_mean("Nuudt", std::array<std::string_view, 3>{"Nuudr", "Xprop", "Muuds"}),
      "Nuudr");
  EXPECT_EQ(
      afsmc::did_you_mean("Xprob", std::array<std::string_view, 3>{"Nuudr", "Xprop", "Muuds"}),
      "Xprop");
  EXPECT_EQ(
      afsmc::did_you_mean("completely_different", std::array<std::string_view, 2>{"Xuu", "B"}), "");
}

}  // namespace
