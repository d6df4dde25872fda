// sim::Run::law: every plant's channels say what their law logs, by role, and κ̂ at the end.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "afsmc/report_sink.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace {

//! "final_kappa" of a law's report (what metrics.json writes).
class FinalKappa final : public afsmc::ReportSink {
 public:
  void number(std::string_view key, double value) override {
    if (depth_ == 0 && key == "final_kappa") value_ = value;
  }
  void integer(std::string_view, std::int64_t) override {}
  void boolean(std::string_view, bool) override {}
  void text(std::string_view, std::string_view) override {}
  void numbers(std::string_view, std::span<const double>) override {}
  void begin_object(std::string_view) override { ++depth_; }
  void end_object() override { --depth_; }
  double value_ = std::nan("");

 private:
  int depth_ = 0;
};

std::unique_ptr<afsmc::sim::Run> flown(const std::string& plant, const char* law) {
  const std::string p = "plant=" + plant;
  std::vector<std::string> sets{p, "simulation.duration_s=2"};
  {
    const auto run = afsmc::io::assemble(afsmc::io::read_scenario("", "law.toml", sets));
    for (std::size_t c = 0; c < run->channel_count(); ++c)
      sets.push_back(fmt::format("{}.controller={}", run->channel(c).name, law));
  }
  auto run = afsmc::io::assemble(afsmc::io::read_scenario("", "law.toml", sets));
  run->run();
  return run;
}

TEST(LawSummary, EveryPlantsChannelsNameTheirLawsColumnsByRole) {
  for (const afsmc::PlantId id : afsmc::kPlantIds) {
    const std::string plant(afsmc::kPlants.name(id));
    SCOPED_TRACE(plant);
    const auto has = [](const afsmc::sim::Run& r, const std::string& name) {
      return std::find(r.columns().begin(), r.columns().end(), name) != r.columns().end();
    };
    const auto afsmc_run = flown(plant, "afsmc");
    for (std::size_t c = 0; c < afsmc_run->channel_count(); ++c) {
      const afsmc::sim::LawSummary law = afsmc_run->law(c);
      EXPECT_EQ(law.controller, "afsmc");
      for (const std::string* column : {&law.sliding, &law.lyapunov, &law.switching_gain})
        EXPECT_TRUE(has(*afsmc_run, *column)) << *column;
      EXPECT_FALSE(law.singletons.empty());
      for (const std::string& b : law.singletons)
        EXPECT_TRUE(has(*afsmc_run, b)) << b;
      FinalKappa report;
      afsmc_run->report(c, report);
      EXPECT_TRUE(std::isfinite(law.final_switching_gain));
      EXPECT_EQ(law.final_switching_gain, report.value_) << "the value metrics.json reports";
    }
    const auto smc_run = flown(plant, "smc");
    for (std::size_t c = 0; c < smc_run->channel_count(); ++c) {
      const afsmc::sim::LawSummary law = smc_run->law(c);
      EXPECT_EQ(law.controller, "smc");
      EXPECT_TRUE(has(*smc_run, law.sliding));
      EXPECT_TRUE(law.switching_gain.empty()) << "the SMC adapts no gain";
      EXPECT_TRUE(law.singletons.empty());
      EXPECT_TRUE(std::isnan(law.final_switching_gain));
    }
  }
}

}  // namespace
