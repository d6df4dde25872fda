// Monte Carlo campaigns: validation before any run, determinism across threads and splits,
// failures recorded, statistics, envelope sampling, record serialization.
#include "afsmc_io/campaign.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "afsmc_io/campaign_outputs.hpp"
#include "afsmc_io/campaign_runner.hpp"
#include "afsmc_io/campaign_seeds.hpp"
#include "afsmc_io/campaign_summary.hpp"
#include "afsmc_io/envelope.hpp"
#include "afsmc_io/sample_statistics.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "afsmc_io/text_format.hpp"

namespace {

using afsmc::io::Campaign;
using afsmc::io::CampaignError;
using afsmc::io::CampaignOptions;
using afsmc::io::RunOutcome;
using afsmc::io::RunRecord;

const std::filesystem::path kScenario =
    std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / "paper-disturbed.toml";

CampaignOptions short_campaign(std::int64_t runs, std::vector<std::string> vary = {}) {
  CampaignOptions o;
  o.scenario_file = kScenario;
  o.runs = runs;
  o.vary = std::move(vary);
  o.sets = {"simulation.duration_s=4"};
  return o;
}

std::string error_of(const CampaignOptions& o) {
  try {
    const Campaign c(o);
  } catch (const CampaignError& e) {
    return e.what();
  } catch (const afsmc::io::ScenarioError& e) {
    return std::string("ScenarioError: ") + e.what();
  }
  return {};
}

TEST(CampaignValidation, RejectsBadArgumentsBeforeAnyRunNamingThem) {
  EXPECT_NE(error_of(short_campaign(0)).find("--runs: must be ≥ 1, got 0"), std::string::npos);
  EXPECT_NE(error_of(short_campaign(-3)).find("--runs"), std::string::npos);
  // A key that does not exist, with the reader's did-you-mean.
  const std::string unknown = error_of(short_campaign(2, {"depth.kk1=uniform(0.1,0.3)"}));
  EXPECT_NE(unknown.find("--vary depth.kk1=uniform(0.1, 0.3)"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean"), std::string::npos) << unknown;
  EXPECT_NE(error_of(short_campaign(2, {"vehicle.coefficients.Zuudz=normal(-9.64,1)"}))
                .find("unknown REMUS 100 coefficient"),
            std::string::npos);
  // Not a number.
  EXPECT_NE(error_of(short_campaign(2, {"depth.controller=uniform(0,1)"})).find("depth.controller"),
            std::string::npos);
  // An integer key cannot take a continuous distribution.
  EXPECT_NE(error_of(short_campaign(2, {"depth.afsmc.rules=uniform(4,8)"})).find("integer"),
            std::string::npos);
  EXPECT_EQ(error_of(short_campaign(2, {"depth.afsmc.rules=choice(6)"})), "");
  EXPECT_NE(error_of(short_campaign(2, {"depth.k1=uniform(1)"})).find("uniform takes 2 numbers"),
            std::string::npos);
  EXPECT_NE(error_of(short_campaign(2, {"simulation.seed=choice(1,2)"})).find("derived"),
            std::string::npos);
  EXPECT_NE(error_of(short_campaign(2, {"depth.k1=uniform(0.1,0.2)", "depth.k1=uniform(0.2,0.3)"}))
                .find("varied twice"),
            std::string::npos);
  CampaignOptions both = short_campaign(2, {"depth.k1=uniform(0.1,0.2)"});
  both.sets.push_back("depth.k1=0.15");
  EXPECT_NE(error_of(both).find("also given by --set"), std::string::npos);
  CampaignOptions bad_set = short_campaign(2);
  bad_set.sets.push_back("depth.k1=-1");
  EXPECT_NE(error_of(bad_set).find("ScenarioError: --set depth.k1=-1"), std::string::npos);
  // Every representative invalid: no value of the distribution can be flown.
  EXPECT_NE(error_of(short_campaign(2, {"depth.k1=uniform(-2,-1)"})).find("must be > 0"),
            std::string::npos);
  // Some values invalid but the mean valid: accepted (those runs become bad_input).
  EXPECT_EQ(error_of(short_campaign(2, {"depth.k1=uniform(-0.1,0.3)"})), "");
}

// A sweep's tables and heat maps are two-dimensional: a third --grid axis is refused, naming it,
// instead of being folded into the others.
TEST(CampaignValidation, RefusesAThirdGridAxisNamingIt) {
  CampaignOptions o = short_campaign(0);
  o.grid = {"vehicle.fin_coefficient_factor=1:2:2", "current.max_mps=0.6:0.9:2",
            "depth.k1=0.1:0.2:2"};
  const std::string third = error_of(o);
  EXPECT_NE(third.find("at most 2 --grid axes, got 3"), std::string::npos) << third;
  EXPECT_NE(third.find("--grid depth.k1=0.1:0.2:2"), std::string::npos) << third;
  o.grid.pop_back();
  EXPECT_EQ(error_of(o), "");
  EXPECT_EQ(Campaign(o).grid_axes(), 2U);
}

TEST(Campaign, OverridesApplySetsThenDrawsThenTheDerivedSeed) {
  CampaignOptions o =
      short_campaign(3, {"depth.k1=uniform(0.1,0.3)", "current.max_mps=choice(0.6,0.9)"});
  o.seed = 77;
  const Campaign c(o);
  std::vector<double> drawn;
  const auto overrides = c.overrides(2, &drawn);
  ASSERT_EQ(overrides.size(), 4U);
  ASSERT_EQ(drawn.size(), 2U);
  EXPECT_EQ(overrides[0], "simulation.duration_s=4");
  EXPECT_EQ(overrides[1], "depth.k1=" + fmt::format("{}", drawn[0]));
  EXPECT_EQ(drawn[0], c.vary()[0].distribution.draw(afsmc::io::vary_seed(77, 2, 0)));
  EXPECT_TRUE(drawn[1] == 0.6 || drawn[1] == 0.9);
  EXPECT_EQ(overrides[3], fmt::format("simulation.seed={}", afsmc::io::run_seed(77, 2)));
  EXPECT_EQ(c.seed(), 77U);
  // Default campaign seed: the scenario's.
  EXPECT_EQ(Campaign(short_campaign(1)).seed(), 1U);
  EXPECT_EQ(c.run_folder(2), "0002");
}

TEST(Campaign, RunsCsvIsIdenticalForAnyThreadCountAndAnySplit) {
  const Campaign c(short_campaign(
      6, {"vehicle.fin_coefficient_factor=uniform(1,2.5)", "vehicle.z0_m=uniform(0,3)"}));
  const auto one = afsmc::io::run_campaign(c, {0, 6}, {1});
  const auto three = afsmc::io::run_campaign(c, {0, 6}, {3});
  auto split = afsmc::io::run_campaign(c, {3, 6}, {2});
  auto first = afsmc::io::run_campaign(c, {0, 3}, {1});
  split.merge(std::move(first));  // a later block first, as a gather may deliver them
  const std::string csv = afsmc::io::runs_csv(c, one);
  EXPECT_EQ(afsmc::io::runs_csv(c, three), csv);
  EXPECT_EQ(afsmc::io::runs_csv(c, split), csv);
  EXPECT_EQ(afsmc::io::envelope_csv(c, split), afsmc::io::envelope_csv(c, one));
  // The runs do differ: a current realization and drawn values of their own.
  EXPECT_NE(one.at(0).seed, one.at(1).seed);
  EXPECT_NE(one.at(0).metrics[0], one.at(1).metrics[0]);
  EXPECT_NE(one.at(0).drawn[0], one.at(1).drawn[0]);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
  // Column names without dots (MATLAB's readtable would mangle them).
  EXPECT_EQ(
      csv.substr(0, csv.find('\n'))
          .find("index,seed,vehicle_fin_coefficient_factor,vehicle_z0_m,status,failure_reason,"
                "acceptance_passed,depth_iae"),
      0U);
  EXPECT_EQ(csv.substr(0, csv.find('\n')).find('.'), std::string::npos);
}

TEST(Campaign, AnOutOfRangeDrawIsARecordedBadInputAndTheOthersFly) {
  const Campaign c(short_campaign(16, {"depth.k1=uniform(-0.1,0.3)"}));
  const auto results = afsmc::io::run_campaign(c, {0, 16}, {2});
  int bad = 0, finished = 0;
  for (std::int64_t i = 0; i < 16; ++i) {
    const RunRecord r = results.at(i);
    ASSERT_NE(r.outcome, RunOutcome::not_run);
    if (r.outcome == RunOutcome::bad_input) {
      ++bad;
      EXPECT_LT(r.drawn[0], 0.0);
      EXPECT_EQ(r.reason.find("--vary (drawn) depth.k1="), 0U) << r.reason;
      EXPECT_NE(r.reason.find("must be > 0"), std::string::npos) << r.reason;
      EXPECT_EQ(r.seed, afsmc::io::run_seed(c.seed(), r.index));
      EXPECT_TRUE(std::isnan(r.metrics[0]));
    } else {
      ++finished;
      EXPECT_GT(r.drawn[0], 0.0);
      EXPECT_EQ(r.outcome, RunOutcome::finished);
    }
  }
  EXPECT_GT(bad, 0);  // P(k1 < 0) = 1/4 per run
  EXPECT_GT(finished, 0);
  EXPECT_EQ(results.envelope().runs(), finished);  // the finished runs make the envelope
  const auto summary = afsmc::io::summarize_campaign(results);
  EXPECT_EQ(summary.bad_input, bad);
  EXPECT_EQ(summary.finished, finished);
  EXPECT_EQ(summary.metrics[0].count, finished);
}

TEST(Campaign, DivergingRunsAreRecordedWithTheirTimeAndTheCampaignGoesOn) {
  CampaignOptions o = short_campaign(8, {"vehicle.coefficients.Muq=uniform(-2,40)"});
  o.sets = {"simulation.duration_s=20", "depth.controller=fixed", "depth.fixed.command=13",
            "vehicle.coefficients.Mqq=0"};
  const Campaign c(o);
  const auto results = afsmc::io::run_campaign(c, {0, 8}, {2});
  int diverged = 0;
  for (std::int64_t i = 0; i < 8; ++i) {
    const RunRecord r = results.at(i);
    ASSERT_TRUE(r.outcome == RunOutcome::finished || r.outcome == RunOutcome::diverged);
    if (r.outcome == RunOutcome::diverged) {
      ++diverged;
      EXPECT_EQ(r.reason.find("diverged at t = "), 0U) << r.reason;
      EXPECT_FALSE(r.acceptance_passed);
    }
  }
  EXPECT_GT(diverged, 0);
  EXPECT_EQ(results.envelope().runs(), 8 - diverged);  // a diverged run has no envelope
  const std::string json =
      afsmc::io::summary_json(c, results, afsmc::io::summarize_campaign(results), {});
  EXPECT_NE(json.find(fmt::format("\"diverged\": {}", diverged)), std::string::npos);
}

// The pass rate by drawn value (summary.md, summary.json): ten equal bins over a uniform's
// [a, b], one per distinct value of a choice; each run counted once per key, in the bin of its
// drawn value; the rejected draws (k1 < 0) only in bins that reach below 0. summary.md lists
// every run that did not pass with its drawn values.
TEST(Campaign, PassRateByDrawnValueAndTheFailedRunsWithTheirDraws) {
  const Campaign c(
      short_campaign(40, {"depth.k1=uniform(-0.1,0.3)", "current.max_mps=choice(0.6,0.3,0.6)"}));
  const auto results = afsmc::io::run_campaign(c, {0, 40}, {2});
  const auto summary = afsmc::io::summarize_campaign(results, c.vary());
  ASSERT_EQ(summary.pass_rate.size(), 2U);
  const auto& k1 = summary.pass_rate[0];
  ASSERT_EQ(k1.size(), static_cast<std::size_t>(afsmc::io::kPassRateBins));
  EXPECT_EQ(k1.front().lo, -0.1);
  EXPECT_EQ(k1.back().hi, 0.3);
  std::vector<std::int64_t> expected(k1.size(), 0);
  for (std::int64_t i = 0; i < 40; ++i) {
    const double x = results.at(i).drawn[0];
    std::size_t b = 0;
    while (b + 1 < k1.size() && x >= k1[b + 1].lo)
      ++b;
    ++expected[b];
  }
  std::int64_t runs = 0, bad = 0;
  for (std::size_t b = 0; b < k1.size(); ++b) {
    EXPECT_EQ(k1[b].runs, expected[b]) << b;
    EXPECT_EQ(k1[b].passed, 0);  // 4 s runs do not reach 10 m
    if (k1[b].lo >= 0.0) {
      EXPECT_EQ(k1[b].bad_input, 0) << b;
    }
    runs += k1[b].runs;
    bad += k1[b].bad_input;
  }
  EXPECT_EQ(runs, 40);
  EXPECT_EQ(bad, summary.bad_input);
  EXPECT_GT(bad, 0);
  const auto& current = summary.pass_rate[1];
  ASSERT_EQ(current.size(), 2U);
  EXPECT_EQ(current[0].lo, 0.3);
  EXPECT_EQ(current[1].lo, 0.6);
  EXPECT_EQ(current[0].runs + current[1].runs, 40);

  const std::string md = afsmc::io::summary_markdown(c, results, summary, {});
  EXPECT_NE(md.find("## Pass rate by `depth.k1`"), std::string::npos) << md;
  EXPECT_NE(md.find("## Pass rate by `current.max_mps`"), std::string::npos) << md;
  EXPECT_NE(md.find("## Failed runs (40)"), std::string::npos) << md;
  const RunRecord r0 = results.at(0);
  EXPECT_NE(md.find(fmt::format("| 0 | {} | {} | {} |", r0.seed, afsmc::io::md_number(r0.drawn[0]),
                                afsmc::io::md_number(r0.drawn[1]))),
            std::string::npos)
      << md;
  const std::string json = afsmc::io::summary_json(c, results, summary, {});
  EXPECT_NE(json.find("\"pass_rate\": [{\"lo\": -0.1, "), std::string::npos) << json;
}

TEST(Campaign, SummaryJsonListsTheFirstThousandFailedRunsOnly) {
  // 1003 runs of 0.2 s: none reaches 10 m, so every one fails its acceptance.
  CampaignOptions o = short_campaign(1003);
  o.sets = {"simulation.duration_s=0.2"};
  const Campaign c(o);
  const auto results = afsmc::io::run_campaign(c, {0, 1003}, {2});
  const std::string json =
      afsmc::io::summary_json(c, results, afsmc::io::summarize_campaign(results), {});
  EXPECT_NE(json.find("\"failures\": 1003"), std::string::npos);
  EXPECT_NE(json.find("\"failed_runs_listed\": 1000"), std::string::npos);
  std::size_t listed = 0;
  for (std::size_t p = json.find("{\"index\": "); p != std::string::npos;
       p = json.find("{\"index\": ", p + 1))
    ++listed;
  EXPECT_EQ(listed, 1000U);
  EXPECT_NE(json.find("{\"index\": 999,"), std::string::npos);
  EXPECT_EQ(json.find("{\"index\": 1000,"), std::string::npos);
}

TEST(Campaign, AStopRequestedBeforehandStartsNoRun) {
  const Campaign c(short_campaign(5));
  const std::atomic<bool> stop{true};
  std::atomic<std::int64_t> completed{0};
  const auto results = afsmc::io::run_campaign(c, {0, 5}, {2, &stop, &completed});
  ASSERT_EQ(results.range().size(), 5);
  for (std::int64_t i = 0; i < 5; ++i)
    EXPECT_EQ(results.outcome(i), RunOutcome::not_run);
  EXPECT_EQ(completed.load(), 0);
  const std::string csv = afsmc::io::runs_csv(c, results);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1);  // the header only
}

TEST(CampaignRunner, BlocksPartitionTheRunsContiguously) {
  for (const std::int64_t n : {0, 1, 5, 12, 1000, 1001}) {
    for (int size = 1; size <= 7; ++size) {
      std::int64_t next = 0, smallest = n, largest = 0;
      for (int rank = 0; rank < size; ++rank) {
        const auto b = afsmc::io::block_of(n, rank, size);
        EXPECT_EQ(b.begin, next) << n << " " << rank << "/" << size;
        next = b.end;
        smallest = std::min(smallest, b.size());
        largest = std::max(largest, b.size());
      }
      EXPECT_EQ(next, n);
      EXPECT_LE(largest - smallest, 1);
    }
  }
}

TEST(CampaignResults, RoundTripBitForBit) {
  const Campaign c(short_campaign(3, {"vehicle.z0_m=uniform(0,3)"}));
  auto results = afsmc::io::run_campaign(c, {0, 3}, {1});
  RunRecord odd = results.at(1);
  odd.outcome = RunOutcome::bad_input;
  odd.reason = "a \"quoted\", comma'd\nreason";
  results.put(odd);
  std::string bytes;
  results.encode(bytes);
  const auto back = afsmc::io::CampaignResults::decode(bytes);
  ASSERT_EQ(back.range().size(), 3);
  for (std::int64_t i = 0; i < 3; ++i) {
    const RunRecord a = back.at(i), b = results.at(i);
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.outcome, b.outcome);
    EXPECT_EQ(a.reason, b.reason);
    EXPECT_EQ(a.acceptance_passed, b.acceptance_passed);
    EXPECT_EQ(std::memcmp(a.metrics.data(), b.metrics.data(), sizeof(double) * a.metrics.size()),
              0);
    EXPECT_EQ(a.drawn, b.drawn);
  }
  EXPECT_EQ(afsmc::io::runs_csv(c, back), afsmc::io::runs_csv(c, results));
  EXPECT_EQ(afsmc::io::envelope_csv(c, back), afsmc::io::envelope_csv(c, results));
  // The reason is one quoted CSV field.
  EXPECT_NE(afsmc::io::runs_csv(c, back).find("\"a \"\"quoted\"\", comma'd\nreason\""),
            std::string::npos);
  EXPECT_THROW(
      (void)afsmc::io::CampaignResults::decode(std::string_view(bytes).substr(0, bytes.size() - 3)),
      std::runtime_error);
}

// A campaign of each benchmark plant records that plant's channel, its final errors and the
// states its acceptance bounds at the end — deterministically over threads and splits, and
// through the byte codec the MPI ranks exchange.
struct BenchmarkCampaign {
  const char* scenario;
  const char* vary;
  const char* metrics;   // runs.csv's metric columns
  const char* envelope;  // envelope.csv's header
  const char* duration;  // a --set of the run's length
};

class BenchmarkCampaigns : public ::testing::TestWithParam<BenchmarkCampaign> {};

TEST_P(BenchmarkCampaigns, RecordTheirOwnChannelsDeterministically) {
  const BenchmarkCampaign& b = GetParam();
  CampaignOptions o;
  o.scenario_file = std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / b.scenario;
  o.runs = 6;
  o.vary = {b.vary};
  o.sets = {b.duration};  // short: what is tested is the records, not the flights
  const Campaign c(o);
  const auto one = afsmc::io::run_campaign(c, {0, 6}, {1});
  const auto two = afsmc::io::run_campaign(c, {0, 6}, {2});
  auto split = afsmc::io::run_campaign(c, {2, 6}, {2});
  split.merge(afsmc::io::run_campaign(c, {0, 2}, {1}));
  const std::string csv = afsmc::io::runs_csv(c, one);
  EXPECT_EQ(afsmc::io::runs_csv(c, two), csv);
  EXPECT_EQ(afsmc::io::runs_csv(c, split), csv);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_TRUE(header.ends_with(b.metrics)) << header;
  const std::string envelope = afsmc::io::envelope_csv(c, one);
  EXPECT_EQ(envelope.substr(0, envelope.find('\n')), b.envelope);
  EXPECT_EQ(afsmc::io::envelope_csv(c, split), envelope);

  // Every run finished, with a value in every metric but the settling time (never settled
  // within the 2 % band is NaN by definition) — none of it made up.
  for (std::int64_t i = 0; i < 6; ++i) {
    const RunRecord r = one.at(i);
    EXPECT_EQ(r.outcome, RunOutcome::finished) << r.reason;
    ASSERT_EQ(r.metrics.size(), c.metrics().size());
    for (std::size_t m = 0; m < r.metrics.size(); ++m) {
      if (c.metrics()[m].base == "settling_time") continue;
      EXPECT_TRUE(std::isfinite(r.metrics[m])) << c.metrics()[m].name << " of run " << i;
    }
  }

  // The codec carries the plant's metrics: a part of another plant's campaign cannot merge.
  std::string bytes;
  one.encode(bytes);
  const auto back = afsmc::io::CampaignResults::decode(bytes);
  EXPECT_EQ(afsmc::io::runs_csv(c, back), csv);
  EXPECT_EQ(afsmc::io::envelope_csv(c, back), envelope);
  const Campaign remus(short_campaign(1));
  auto other = afsmc::io::run_campaign(remus, {6, 7}, {1});
  EXPECT_THROW(other.merge(afsmc::io::CampaignResults::decode(bytes)), std::invalid_argument);

  const auto summary = afsmc::io::summarize_campaign(one, c.vary());
  EXPECT_EQ(summary.metrics.size(), c.metrics().size());
  EXPECT_EQ(summary.finished, 6);
}

INSTANTIATE_TEST_SUITE_P(
    Plants, BenchmarkCampaigns,
    ::testing::Values(
        BenchmarkCampaign{
            "ball-beam.toml", "ball_beam.ball_mass_kg=uniform(0.04,0.08)",
            "position_iae_m_s,position_settling_time_s,position_steady_state_error_m,"
            "position_actuator_variation_N_m_per_s,position_high_frequency_power_N2_m2,"
            "position_saturation_fraction,final_position_error_m",
            "t,r_m_min,r_m_p5,r_m_p50,r_m_p95,r_m_max,runs,quantile_runs",
            "simulation.duration_s=5"},
        BenchmarkCampaign{"cart-pole.toml", "cart_pole.theta0_deg=uniform(-15,15)",
                          "cart_iae_m_s,cart_settling_time_s,cart_steady_state_error_m,"
                          "cart_actuator_variation_N_per_s,cart_high_frequency_power_N2,"
                          "cart_saturation_fraction,final_cart_error_m,final_theta_deg",
                          "t,x_m_min,x_m_p5,x_m_p50,x_m_p95,x_m_max,runs,quantile_runs",
                          "simulation.duration_s=5"},
        BenchmarkCampaign{
            "tora.toml", "tora.xi0_nd=uniform(0.5,1.5)",
            "platform_iae_nd_s,platform_settling_time_s,platform_steady_state_error_nd,"
            "platform_actuator_variation_nd_per_s,platform_high_frequency_power_nd2,"
            "platform_saturation_fraction,final_platform_error_nd",
            "t,xi_nd_min,xi_nd_p5,xi_nd_p50,xi_nd_p95,xi_nd_max,runs,quantile_runs",
            "simulation.duration_s=20"}));

TEST(EnvelopeAccumulator, ExactMinMaxOverAllRunsQuantilesOverTheFirstIndicesAnyOrder) {
  constexpr std::int64_t n = afsmc::io::EnvelopeAccumulator::kQuantileRuns + 500;
  const auto run = [](std::int64_t i) {
    const double v = static_cast<double>((i * 7919) % 3001);  // a permutation-like spread
    return std::vector<std::vector<double>>{{v, -v}, {2 * v, std::nan("")}};
  };
  afsmc::io::EnvelopeAccumulator forward(2, 2), backward(2, 2), left(2, 2), right(2, 2);
  for (std::int64_t i = 0; i < n; ++i)
    forward.add(i, run(i));
  for (std::int64_t i = n; i-- > 0;)
    (i < n / 2 ? left : right).add(i, run(i));
  for (std::int64_t i = n; i-- > 0;)
    backward.add(i, run(i));
  right.merge(left);
  // Bit for bit (NaN where no run has a value).
  const auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
  };
  for (const auto* e : {&backward, &right}) {
    for (std::size_t c = 0; c < 2; ++c) {
      const auto a = forward.bands(c), b = e->bands(c);
      EXPECT_TRUE(same(a.min, b.min));
      EXPECT_TRUE(same(a.max, b.max));
      EXPECT_TRUE(same(a.p5, b.p5));
      EXPECT_TRUE(same(a.p50, b.p50));
      EXPECT_TRUE(same(a.p95, b.p95));
      EXPECT_EQ(a.count, b.count);
    }
  }
  const auto b0 = forward.bands(0);
  double lo = 1e300, hi = -1e300;
  for (std::int64_t i = 0; i < n; ++i) {
    lo = std::min(lo, run(i)[0][0]);
    hi = std::max(hi, run(i)[0][0]);
  }
  EXPECT_EQ(b0.min[0], lo);
  EXPECT_EQ(b0.max[0], hi);
  EXPECT_EQ(b0.count[0], n);
  EXPECT_EQ(b0.quantile_count[0], afsmc::io::EnvelopeAccumulator::kQuantileRuns);
  EXPECT_EQ(forward.bands(1).count[1], 0);  // only NaN there
  EXPECT_TRUE(std::isnan(forward.bands(1).p50[1]));
  EXPECT_EQ(forward.quantile_runs(), afsmc::io::EnvelopeAccumulator::kQuantileRuns);
}

TEST(Envelope, TheStreamingSamplerAgreesWithTheBatchOne) {
  // Logged every 0.05 s over 10 s, sampled on a grid of stride 3 (and one instant past the end).
  std::vector<double> t, y;
  for (int k = 0; k <= 200; ++k) {
    t.push_back(0.05 * k);
    y.push_back(std::sin(0.3 * k) + 0.01 * k);
  }
  afsmc::io::EnvelopeGrid g = afsmc::io::EnvelopeGrid::of_run(10.0, 0.05, 70);
  g.t.push_back(10.5);
  afsmc::io::GridSampler sampler(g, {"y"});
  const std::vector<std::string> names{"t", "x", "y"};
  sampler.header(names);
  for (std::size_t k = 0; k < t.size(); ++k) {
    const std::array<double, 3> row{t[k], 0.0, y[k]};
    sampler.row(row);
  }
  const auto batch = afsmc::io::sample_on_grid(t, y, g), streamed = sampler.samples(0);
  ASSERT_EQ(batch.size(), streamed.size());
  for (std::size_t j = 0; j < batch.size(); ++j) {
    if (std::isnan(batch[j])) {
      EXPECT_TRUE(std::isnan(streamed[j])) << j;
    } else {
      EXPECT_EQ(batch[j], streamed[j]) << j;
    }
  }
  EXPECT_TRUE(std::isnan(streamed.back()));
}

TEST(SampleStatistics, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(afsmc::io::quantile_of_sorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(afsmc::io::quantile_of_sorted(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(afsmc::io::quantile_of_sorted(v, 1.0), 4.0);
  std::vector<double> w;
  for (int i = 1; i <= 101; ++i)
    w.push_back(i);
  EXPECT_DOUBLE_EQ(afsmc::io::quantile_of_sorted(w, 0.05), 6.0);
  EXPECT_DOUBLE_EQ(afsmc::io::quantile_of_sorted(w, 0.95), 96.0);
}

TEST(SampleStatistics, SummaryCountsMissingAndFindsTheWorstRun) {
  const std::vector<double> values{0.5, std::nan(""), -3.0, 2.0};
  const std::vector<std::int64_t> runs{10, 11, 12, 13};
  const auto cost = afsmc::io::summarize(values, runs, false);
  EXPECT_EQ(cost.count, 3);
  EXPECT_EQ(cost.missing, 1);
  EXPECT_DOUBLE_EQ(cost.mean, -0.5 / 3);
  EXPECT_NEAR(cost.std,
              std::sqrt(((0.5 + 0.5 / 3) * (0.5 + 0.5 / 3) + (-3 + 0.5 / 3) * (-3 + 0.5 / 3) +
                         (2 + 0.5 / 3) * (2 + 0.5 / 3)) /
                        2),
              1e-12);
  EXPECT_EQ(cost.worst, 2.0);
  EXPECT_EQ(cost.worst_index, 13);
  const auto error = afsmc::io::summarize(values, runs, true);
  EXPECT_EQ(error.worst, -3.0);
  EXPECT_EQ(error.worst_index, 12);
  EXPECT_EQ(error.min, -3.0);
  EXPECT_EQ(error.max, 2.0);
  const auto none = afsmc::io::summarize(std::vector<double>{std::nan("")}, runs, false);
  EXPECT_EQ(none.count, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_EQ(none.worst_index, -1);
}

TEST(Envelope, GridThinsTheLogGridToAtMostMaxPoints) {
  const auto g = afsmc::io::EnvelopeGrid::of_run(200.0, 0.05);
  ASSERT_EQ(g.t.size(), 801U);  // 4001 rows, stride 5
  EXPECT_DOUBLE_EQ(g.t[1], 0.25);
  EXPECT_DOUBLE_EQ(g.t.back(), 200.0);
  EXPECT_EQ(afsmc::io::EnvelopeGrid::of_run(10.0, 0.05).t.size(), 201U);  // stride 1
  EXPECT_LE(afsmc::io::EnvelopeGrid::of_run(1e4, 0.01, 1000).t.size(), 1000U);
}

TEST(Envelope, SamplesExactlyAtLoggedTimesInterpolatesBetweenNanAfterTheEnd) {
  const std::vector<double> t{0.0, 0.5, 1.0}, y{0.0, 1.0, 3.0};
  afsmc::io::EnvelopeGrid g;
  g.t = {0.0, 0.25, 0.5, 0.75, 1.0, 1.5};
  const auto s = afsmc::io::sample_on_grid(t, y, g);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_DOUBLE_EQ(s[1], 0.5);
  EXPECT_EQ(s[2], 1.0);
  EXPECT_DOUBLE_EQ(s[3], 2.0);
  EXPECT_EQ(s[4], 3.0);
  EXPECT_TRUE(std::isnan(s[5]));
}

TEST(Envelope, BandsPerInstantOverTheRunsThatHaveAValue) {
  const std::vector<double> a{1, 10}, b{2, std::nan("")}, c{3, 30};
  const std::vector<const std::vector<double>*> runs{&a, &b, &c};
  const auto bands = afsmc::io::envelope_bands(runs, 2);
  EXPECT_EQ(bands.min[0], 1.0);
  EXPECT_EQ(bands.max[0], 3.0);
  EXPECT_EQ(bands.p50[0], 2.0);
  EXPECT_DOUBLE_EQ(bands.p5[0], 1.1);
  EXPECT_EQ(bands.count[1], 2);
  EXPECT_EQ(bands.p50[1], 20.0);
}

}  // namespace
