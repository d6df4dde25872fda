// docs/outputs.md documents what the program writes: its metrics table is generated from the
// declarations (metric_fields) and must equal them; a drift fails here. To rewrite the table:
//   AFSMC_UPDATE_DOCS=1 build/bin/output_tests --gtest_filter='OutputsDoc.*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "afsmc_io/metric_fields.hpp"
#include "afsmc_io/scenario_file.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The text between `<!-- NAME:begin -->` and `<!-- NAME:end -->` of docs/outputs.md equals
// `table` (or is rewritten to it under AFSMC_UPDATE_DOCS).
void expect_generated(const std::string& name, const std::string& table) {
  const fs::path page = fs::path(AFSMC_SOURCE_DIR) / "docs/outputs.md";
  std::string doc = read(page);
  const std::string begin = "<!-- " + name + ":begin -->\n";
  const std::string end = "<!-- " + name + ":end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  ASSERT_NE(a, std::string::npos) << page << ": no " << begin;
  ASSERT_NE(b, std::string::npos) << page << ": no " << end;
  const std::string written = doc.substr(a + begin.size(), b - a - begin.size());
  if (written != table && std::getenv("AFSMC_UPDATE_DOCS") != nullptr) {
    doc.replace(a + begin.size(), b - a - begin.size(), table);
    std::ofstream(page, std::ios::binary) << doc;
    GTEST_SKIP() << "rewrote the table " << name << " of " << page;
  }
  EXPECT_EQ(written, table) << "docs/outputs.md's table " << name
                            << " has drifted; rewrite it with AFSMC_UPDATE_DOCS=1 "
                               "build/bin/output_tests --gtest_filter='OutputsDoc.*'";
}

std::unique_ptr<afsmc::sim::Run> paper_nominal() {
  return afsmc::io::prepare_run(fs::path(AFSMC_SOURCE_DIR) / "scenarios/paper-nominal.toml", {});
}

TEST(OutputsDoc, MetricsTableIsTheProgramsOwn) {
  const auto run = paper_nominal();
  std::vector<afsmc::sim::ChannelSpec> channels;
  for (std::size_t c = 0; c < run->channel_count(); ++c)
    channels.push_back(run->channel(c));
  const std::string table = afsmc::io::metric_fields_markdown(channels);
  ASSERT_NE(table.find("`iae_m_s`"), std::string::npos) << table;
  ASSERT_NE(table.find("`iae_deg_s`"), std::string::npos) << table;
  expect_generated("metrics-reference", table);
}

TEST(OutputsDoc, SlidingTableIsTheProgramsOwn) {
  const auto run = paper_nominal();
  std::vector<afsmc::sim::ChannelSpec> channels;
  std::vector<afsmc::sim::SlidingSpec> specs;
  for (std::size_t c = 0; c < run->channel_count(); ++c) {
    channels.push_back(run->channel(c));
    specs.push_back(run->sliding_spec(c));
  }
  const std::string table = afsmc::io::sliding_fields_markdown(channels, specs);
  ASSERT_NE(table.find("`lyapunov.v_max_after_reaching_rad2_per_s2`"), std::string::npos) << table;
  ASSERT_NE(table.find("`sliding.reaching_time_s`"), std::string::npos) << table;
  expect_generated("sliding-reference", table);
}

TEST(OutputsDoc, SpectrumTableIsTheProgramsOwn) {
  const auto run = paper_nominal();
  std::vector<afsmc::sim::ChannelSpec> channels;
  for (std::size_t c = 0; c < run->channel_count(); ++c)
    channels.push_back(run->channel(c));
  const std::string table = afsmc::io::spectrum_fields_markdown(channels);
  ASSERT_NE(table.find("`spectrum.power_above_10hz_deg2`"), std::string::npos) << table;
  ASSERT_NE(table.find("`spectrum.peak_frequency_hz`"), std::string::npos) << table;
  expect_generated("spectrum-reference", table);
}

}  // namespace
