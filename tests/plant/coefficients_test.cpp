// The generated coefficient header agrees with the project's copy of the reference CSV, value by
// value, and every equation parameter of the CSV is in the header.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "plants/remus100/remus100_coefficients.hpp"
#include "reference_csv.hpp"

namespace {

TEST(Remus100Coefficients, HeaderMatchesReferenceCsv) {
  const auto csv = reference_csv_values();
  const afsmc::plants::remus100::Remus100Coefficients c;
  for (const auto& field : afsmc::plants::remus100::kRemus100Fields) {
    const auto it = csv.find(std::string(field.name));
    ASSERT_NE(it, csv.end()) << field.name << " is not in the CSV";
    EXPECT_EQ(c.*field.member, std::stod(it->second)) << field.name;
  }
}

TEST(Remus100Coefficients, EveryCsvCoefficientIsInTheHeader) {
  const auto coefficients = reference_csv_values("coefficient");
  EXPECT_GE(coefficients.size(), 40U);
  for (const auto& [name, value] : coefficients) {
    bool found = false;
    for (const auto& field : afsmc::plants::remus100::kRemus100Fields)
      found |= field.name == name;
    EXPECT_TRUE(found) << name;
  }
}

TEST(Remus100Coefficients, CanonicalChoicesOfTheReferenceReadme) {
  const afsmc::plants::remus100::Remus100Coefficients c;
  EXPECT_EQ(c.B, 306.0);    // Table 2.3, not Table A.1's 308 N
  EXPECT_EQ(c.Yuv, -28.6);  // as printed, not the component sum −38.24
  EXPECT_EQ(c.Zww, -131.0);
  EXPECT_NEAR(std::sqrt(c.Xprop / -c.Xuu), 1.544, 5e-4);
}

}  // namespace
