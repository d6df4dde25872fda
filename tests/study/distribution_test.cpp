// The --vary distributions of a campaign: parser, draws, and the seed derivation.
#include "afsmc_io/distribution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include "afsmc/random.hpp"
#include "afsmc_io/campaign_seeds.hpp"
#include "afsmc_io/sample_statistics.hpp"

namespace {

using afsmc::io::Distribution;
using afsmc::io::DistributionError;
using afsmc::io::VaryKey;
using Kind = Distribution::Kind;

TEST(DistributionParse, AcceptsTheThreeFormsWithBlanksSignsAndExponents) {
  const Distribution u = Distribution::parse(" uniform( 1 , 2.5 ) ");
  EXPECT_EQ(u.kind, Kind::uniform);
  EXPECT_EQ(u.parameters, (std::vector<double>{1.0, 2.5}));
  const Distribution n = Distribution::parse("normal(-9.64,+1e0)");
  EXPECT_EQ(n.kind, Kind::normal);
  EXPECT_EQ(n.parameters, (std::vector<double>{-9.64, 1.0}));
  const Distribution c = Distribution::parse("choice(0.3,0.6,0.9)");
  EXPECT_EQ(c.kind, Kind::choice);
  EXPECT_EQ(c.parameters, (std::vector<double>{0.3, 0.6, 0.9}));
  EXPECT_EQ(Distribution::parse("choice(7)").parameters, std::vector<double>{7.0});
  EXPECT_EQ(c.to_string(), "choice(0.3, 0.6, 0.9)");
}

// Each malformed text, and a fragment its message must contain.
TEST(DistributionParse, RejectsMalformedTextSayingWhy) {
  const std::map<std::string, std::string> cases{
      {"uniform(1)", "uniform takes 2 numbers"},
      {"uniform(1,2,3)", "uniform takes 2 numbers"},
      {"uniform(2,1)", "needs a < b"},
      {"uniform(1,1)", "needs a < b"},
      {"normal(0,-1)", "sigma > 0"},
      {"normal(0,0)", "sigma > 0"},
      {"normal(0)", "normal takes 2 numbers"},
      {"choice()", "at least one number"},
      {"uniform(1,x)", "'x' is not a finite number"},
      {"uniform(1,)", "'' is not a finite number"},
      {"uniform(nan,1)", "not a finite number"},
      {"uniform(-inf,1)", "not a finite number"},
      {"uniform(1,2", "in parentheses"},
      {"uniform(1,2)x", "in parentheses"},
      {"uniform((1,2))", "unbalanced"},
      {"uniform", "in parentheses"},
      {"unifrom(1,2)", "did you mean \"uniform\""},
      {"gamma(1,2)", "unknown distribution 'gamma'"},
      {"", "unknown distribution"},
  };
  for (const auto& [text, fragment] : cases) {
    try {
      (void)Distribution::parse(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const DistributionError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
          << text << " → " << e.what();
    }
  }
}

TEST(VaryKeyParse, SplitsKeyAndDistributionAndNamesTheArgumentInErrors) {
  const VaryKey v = VaryKey::parse("vehicle.coefficients.Zuuds=normal(-9.64,1)");
  EXPECT_EQ(v.key, "vehicle.coefficients.Zuuds");
  EXPECT_EQ(v.distribution.kind, Kind::normal);
  for (const std::string bad : {"depth.k1", "=uniform(0,1)", "depth.k1=uniform(1)"}) {
    try {
      (void)VaryKey::parse(bad);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const DistributionError& e) {
      EXPECT_NE(std::string(e.what()).find("--vary " + bad), std::string::npos) << e.what();
    }
  }
}

TEST(DistributionFormat, ContinuousDrawsAlwaysLookLikeFloatsChoicesAsWritten) {
  EXPECT_EQ(Distribution::parse("uniform(0,3)").format(2.0), "2.0");
  EXPECT_EQ(Distribution::parse("normal(0,1)").format(-0.125), "-0.125");
  EXPECT_EQ(Distribution::parse("normal(0,1)").format(1e-20), "1e-20");
  EXPECT_EQ(Distribution::parse("choice(4,6)").format(4.0), "4");
  EXPECT_EQ(Distribution::parse("choice(0.3)").format(0.3), "0.3");
  EXPECT_EQ(VaryKey::parse("depth.k1=uniform(0.1,0.3)").assignment(0.2), "depth.k1=0.2");
}

TEST(DistributionDraw, UniformStaysInItsIntervalWithTheRightMean) {
  const Distribution d = Distribution::parse("uniform(1,2.5)");
  double sum = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    const double v = d.draw(afsmc::io::vary_seed(7, i, 0));
    ASSERT_GE(v, 1.0);
    ASSERT_LT(v, 2.5);
    sum += v;
  }
  // σ of the mean: 1.5/√12/√N ≈ 0.003
  EXPECT_NEAR(sum / kN, 1.75, 0.012);
}

// b − a beyond the largest double: a + (b − a)·U would be ±inf (or nan), clamped below b to one
// value for every seed. The draws spread over [a, b) all the same, symmetric about 0 here.
TEST(DistributionDraw, UniformOverAWidthBeyondADoubleStillDrawsTheWholeInterval) {
  const Distribution d = Distribution::parse("uniform(-1e308,1e308)");
  std::set<double> values;
  int negative = 0;
  constexpr int kN = 4000;
  for (int i = 0; i < kN; ++i) {
    const double v = d.draw(afsmc::io::vary_seed(5, i, 0));
    ASSERT_TRUE(std::isfinite(v)) << v;
    ASSERT_GE(v, -1e308);
    ASSERT_LT(v, 1e308);
    values.insert(v);
    negative += v < 0.0 ? 1 : 0;
  }
  EXPECT_GT(values.size(), kN * 99 / 100);
  EXPECT_NEAR(negative, kN / 2, 4 * std::sqrt(kN / 4.0));  // 4σ of a fair count
  // The mean stands first among the representatives, finite where a + b overflows.
  const std::vector<double> r = Distribution::parse("uniform(1e308,1.7e308)").representatives();
  ASSERT_EQ(r.size(), 3U);
  EXPECT_TRUE(std::isfinite(r[0])) << r[0];
  EXPECT_GT(r[0], 1e308);
  EXPECT_LT(r[0], 1.7e308);
  // An ordinary width draws exactly a + (b − a)·U, as before (campaigns reproduce their runs).
  const Distribution ordinary = Distribution::parse("uniform(0.1,0.3)");
  afsmc::Xoshiro256ss rng(afsmc::io::vary_seed(9, 3, 1));
  EXPECT_EQ(ordinary.draw(afsmc::io::vary_seed(9, 3, 1)),
            0.1 + (0.3 - 0.1) * afsmc::uniform01(rng));
}

// A --grid axis whose width overflows: every point finite, evenly spaced, the ends included.
TEST(GridAxisPoints, AWidthBeyondADoubleGivesFiniteEvenlySpacedPoints) {
  const std::vector<double> p =
      afsmc::io::parse_grid_axis("vehicle.z0_m=-1e308:1e308:5").distribution.parameters;
  ASSERT_EQ(p.size(), 5U);
  EXPECT_EQ(p.front(), -1e308);
  EXPECT_EQ(p.back(), 1e308);
  for (std::size_t j = 0; j < p.size(); ++j) {
    EXPECT_TRUE(std::isfinite(p[j])) << j << ": " << p[j];
    if (j > 0) {
      EXPECT_LT(p[j - 1], p[j]) << j;
    }
  }
  EXPECT_DOUBLE_EQ(p[1], -5e307);
  EXPECT_EQ(p[2], 0.0);
  EXPECT_DOUBLE_EQ(p[3], 5e307);
  // One point: a.
  EXPECT_EQ(afsmc::io::parse_grid_axis("vehicle.z0_m=-1e308:1e308:1").distribution.parameters,
            std::vector<double>{-1e308});
}

TEST(DistributionDraw, NormalHasItsMeanAndSpread) {
  const Distribution d = Distribution::parse("normal(-9.64,2)");
  double sum = 0, sum2 = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    const double v = d.draw(afsmc::io::vary_seed(3, i, 1));
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / kN;
  EXPECT_NEAR(mean, -9.64, 0.06);  // 4σ of the mean
  EXPECT_NEAR(std::sqrt(sum2 / kN - mean * mean), 2.0, 0.06);
}

TEST(DistributionDraw, ChoiceDrawsEveryValueEquallyOften) {
  const Distribution d = Distribution::parse("choice(0.3,0.6,0.9)");
  std::map<double, int> counts;
  constexpr int kN = 30000;
  for (int i = 0; i < kN; ++i)
    ++counts[d.draw(afsmc::io::vary_seed(11, i, 2))];
  ASSERT_EQ(counts.size(), 3U);
  for (const auto& [value, count] : counts) {
    EXPECT_TRUE(value == 0.3 || value == 0.6 || value == 0.9) << value;
    EXPECT_NEAR(count, kN / 3.0, 4 * std::sqrt(kN * (1.0 / 3) * (2.0 / 3))) << value;
  }
}

TEST(DistributionDraw, IsAPureFunctionOfTheSeed) {
  const Distribution d = Distribution::parse("normal(0,1)");
  EXPECT_EQ(d.draw(42), d.draw(42));
  EXPECT_NE(d.draw(42), d.draw(43));
}

TEST(DistributionRepresentatives, MeanFirstThenTheBounds) {
  EXPECT_EQ(Distribution::parse("uniform(1,3)").representatives(),
            (std::vector<double>{2.0, 1.0, 3.0}));
  EXPECT_EQ(Distribution::parse("normal(5,1)").representatives(),
            (std::vector<double>{5.0, 4.0, 6.0}));
  EXPECT_EQ(Distribution::parse("choice(4,6)").representatives(), (std::vector<double>{4.0, 6.0}));
}

// Vigna's reference outputs of SplitMix64 for the seed 1234567.
TEST(CampaignSeeds, RunSeedsAreTheSplitMix64StreamOfTheCampaignSeedShifted) {
  constexpr std::uint64_t kReference[] = {6457827717110365317ULL, 3203168211198807973ULL,
                                          9817491932198370423ULL, 4593380528125082431ULL,
                                          16408922859458223821ULL};
  afsmc::SplitMix64 stream(1234567);
  for (std::int64_t i = 0; i < 5; ++i) {
    const std::uint64_t next = stream();
    EXPECT_EQ(next, kReference[i]);
    EXPECT_EQ(afsmc::io::splitmix64_output(1234567, static_cast<std::uint64_t>(i) + 1), next);
    EXPECT_EQ(afsmc::io::run_seed(1234567, i), static_cast<std::int64_t>(next >> 1U));
  }
  // Far into the stream, in O(1), equal to stepping there.
  afsmc::SplitMix64 far(99);
  std::uint64_t v = 0;
  for (int i = 0; i < 1000; ++i)
    v = far();
  EXPECT_EQ(afsmc::io::run_seed(99, 999), static_cast<std::int64_t>(v >> 1U));
}

TEST(CampaignSeeds, SeedsAreValidTomlIntegersAndDistinct) {
  std::set<std::int64_t> seeds;
  std::set<std::uint64_t> vary;
  for (std::int64_t i = 0; i < 5000; ++i) {
    const std::int64_t s = afsmc::io::run_seed(1, i);
    EXPECT_GE(s, 0);
    seeds.insert(s);
    for (std::int64_t k = 0; k < 3; ++k)
      vary.insert(afsmc::io::vary_seed(1, i, k));
  }
  EXPECT_EQ(seeds.size(), 5000U);
  EXPECT_EQ(vary.size(), 15000U);
  // Another campaign seed, other runs.
  EXPECT_NE(afsmc::io::run_seed(2, 0), afsmc::io::run_seed(1, 0));
  // A vary stream is not the run's own seed (the current's generator).
  EXPECT_NE(afsmc::io::vary_seed(1, 0, 0), static_cast<std::uint64_t>(afsmc::io::run_seed(1, 0)));
}

}  // namespace

namespace {

// Student's t quantiles against the tables (e.g. NIST/SEMATECH e-Handbook, 1.3.6.7.2).
TEST(Statistics, StudentTQuantilesAreTheTablesOnes) {
  EXPECT_NEAR(afsmc::io::student_t_975(1), 12.706, 5e-4);
  EXPECT_NEAR(afsmc::io::student_t_975(10), 2.228, 5e-4);
  EXPECT_NEAR(afsmc::io::student_t_975(29), 2.045, 5e-4);
  EXPECT_NEAR(afsmc::io::student_t_975(1000), 1.962, 5e-4);
}

TEST(Statistics, TheMeansIntervalIsTOfTheStandardError) {
  const std::vector<double> v{1, 2, 3, 4, 5};
  const std::vector<std::int64_t> i{0, 1, 2, 3, 4};
  const auto s = afsmc::io::summarize(v, i, false);
  const double half = afsmc::io::student_t_975(4) * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_DOUBLE_EQ(s.ci95_lo, 3.0 - half);
  EXPECT_DOUBLE_EQ(s.ci95_hi, 3.0 + half);
  const auto one =
      afsmc::io::summarize(std::vector<double>{7}, std::vector<std::int64_t>{0}, false);
  EXPECT_TRUE(std::isnan(one.ci95_lo));
}

// Exact p-values by hand: n = 5 all positive, W⁺ = 15 of 2⁵ patterns: p = 2/32; n = 4 with
// signs + + + −, ranks 1…4 and the − on rank 1: W⁺ = 9, P(W⁺ ≥ 9) = 2/16 → p = 0.25.
TEST(Statistics, WilcoxonSignedRankExactAndApproximate) {
  EXPECT_DOUBLE_EQ(afsmc::io::wilcoxon_signed_rank_p(std::vector<double>{1, 2, 3, 4, 5}), 0.0625);
  EXPECT_DOUBLE_EQ(afsmc::io::wilcoxon_signed_rank_p(std::vector<double>{-1, 2, 3, 4}), 0.25);
  EXPECT_DOUBLE_EQ(afsmc::io::wilcoxon_signed_rank_p(std::vector<double>{0, 0, 1, 2, 3, 4, 5}),
                   0.0625);  // zeros dropped
  EXPECT_DOUBLE_EQ(afsmc::io::wilcoxon_signed_rank_p(std::vector<double>{0, 0}), 1.0);
  EXPECT_TRUE(std::isnan(afsmc::io::wilcoxon_signed_rank_p(std::vector<double>{})));
  EXPECT_TRUE(std::isnan(afsmc::io::wilcoxon_signed_rank_p(std::vector<double>{1, std::nan("")})));
  // Ties: |±1| twice (mean rank 1.5): W⁺ = 1.5 + 3 = 4.5 of 6; the exact p is 2·P(W⁺ ≥ 4.5)
  // over the 8 patterns {0, 1.5, 1.5, 3, 3, 4.5, 4.5, 6}: 2 · 3/8.
  EXPECT_DOUBLE_EQ(afsmc::io::wilcoxon_signed_rank_p(std::vector<double>{1, -1, 2}), 0.75);
  // Symmetric differences: p = 1; large n: the normal approximation, still symmetric.
  std::vector<double> sym;
  for (int k = 1; k <= 100; ++k)
    sym.push_back(k % 2 == 0 ? k : -k);
  EXPECT_GT(afsmc::io::wilcoxon_signed_rank_p(sym), 0.5);
  std::vector<double> shifted;
  for (int k = 1; k <= 100; ++k)
    shifted.push_back(k);
  EXPECT_LT(afsmc::io::wilcoxon_signed_rank_p(shifted), 1e-15);
}

}  // namespace
