// The scenario fuzzer's one input (docs/fuzzing.md): the reader on the bytes, --set, the
// resolved TOML's round trip, the run's assembly and a few control periods. fuzz_one() is shared
// by the libFuzzer target (fuzzer_main.cpp) and the replay test of the normal build
// (replay_main.cpp).
#include "scenario_fuzzer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "afsmc/scenario.hpp"
#include "afsmc/sim/run.hpp"
#include "afsmc_io/scenario_file.hpp"

#ifndef AFSMC_SOURCE_DIR
#error "AFSMC_SOURCE_DIR must name the source tree (its scenarios/ are the @NAME bases)"
#endif

namespace {

// The work one input may ask for: control periods flown, plant steps (RK4) integrated.
constexpr std::int64_t kMaxControlPeriods = 50;
constexpr double kMaxPlantSteps = 5000;

// AFSMC_FUZZ_VERBOSE set: what became of each input, on stderr.
void note(const std::string& what) {
  static const bool verbose = std::getenv("AFSMC_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "scenario_fuzzer: %s\n", what.c_str());
}

[[noreturn]] void finding(std::string_view what, std::string_view detail) {
  std::fprintf(stderr, "scenario_fuzzer: FINDING: %.*s\n%.*s\n", static_cast<int>(what.size()),
               what.data(), static_cast<int>(detail.size()), detail.data());
  std::fflush(stderr);
  std::abort();
}

struct Shipped {
  std::string name;  // the file's stem, "paper-nominal"
  std::string text;
};

// scenarios/*.toml, by name: the bases an input names with "@NAME".
const std::vector<Shipped>& shipped() {
  static const std::vector<Shipped> all = [] {
    std::vector<Shipped> v;
    const std::filesystem::path dir = std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios";
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      if (e.path().extension() != ".toml") continue;
      std::ifstream in(e.path(), std::ios::binary);
      v.push_back({e.path().stem().string(), std::string(std::istreambuf_iterator<char>(in),
                                                         std::istreambuf_iterator<char>())});
    }
    if (v.empty()) finding("no shipped scenario", dir.string());
    std::sort(v.begin(), v.end(),
              [](const Shipped& a, const Shipped& b) { return a.name < b.name; });
    return v;
  }();
  return all;
}

struct Input {
  std::vector<std::string> overrides;  // the --set arguments
  std::string text;                    // the scenario file's text
  std::string source;                  // its name in messages
};

// The first line of `bytes` (without its '\n'), and `bytes` advanced past it.
std::string_view take_line(std::string_view& bytes) {
  const auto end = bytes.find('\n');
  const std::string_view line = bytes.substr(0, end);
  bytes = end == std::string_view::npos ? std::string_view{} : bytes.substr(end + 1);
  return line;
}

// "--set KEY=VALUE" lines, then either "@NAME" and more text to append to that shipped scenario,
// or the scenario's text. Nothing (not an input) for a NAME no shipped scenario starts with.
std::optional<Input> split(std::string_view bytes) {
  constexpr std::string_view kSet = "--set ";
  Input in;
  while (bytes.starts_with(kSet))
    in.overrides.emplace_back(take_line(bytes).substr(kSet.size()));
  if (!bytes.starts_with('@')) {
    in.text = bytes;
    in.source = "fuzz.toml";
    return in;
  }
  const std::string_view name = take_line(bytes).substr(1);
  for (const Shipped& s : shipped()) {
    if (!s.name.starts_with(name)) continue;
    in.text = s.text + "\n";
    in.text += bytes;
    in.source = s.name + ".toml";
    return in;
  }
  return std::nullopt;
}

// The first line where two texts differ, for a finding's message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a);
  std::istringstream sb(b);
  std::string la;
  std::string lb;
  for (int line = 1;; ++line) {
    const bool ra = static_cast<bool>(std::getline(sa, la));
    const bool rb = static_cast<bool>(std::getline(sb, lb));
    if (!ra && !rb) return "(no line differs)";
    if (!ra || !rb || la != lb)
      return "line " + std::to_string(line) + ":\n  first:  " + (ra ? la : "<end>") +
             "\n  second: " + (rb ? lb : "<end>");
  }
}

void fuzz_input(const Input& in) {
  afsmc::io::ReadScenario read;
  try {
    read = afsmc::io::read_scenario(in.text, in.source, in.overrides);
  } catch (const afsmc::io::ScenarioError& e) {
    note(std::string("rejected: ") + e.what());
    return;  // a scenario that cannot be run, reported as the API says
  }

  // What reads writes a resolved TOML that reads back to the same scenario, and writes the same.
  const std::string resolved = afsmc::io::to_toml(read.scenario);
  afsmc::Scenario again;
  try {
    again = afsmc::io::parse_scenario(resolved, "resolved.toml");
  } catch (const afsmc::io::ScenarioError& e) {
    finding("the resolved TOML does not read back", std::string(e.what()) + "\n" + resolved);
  }
  const std::string rewritten = afsmc::io::to_toml(again);
  if (rewritten != resolved)
    finding("to_toml(read(to_toml(s))) != to_toml(s)", first_difference(resolved, rewritten));
  if (!(again == read.scenario)) finding("read(to_toml(s)) != s (the TOML texts agree)", resolved);

  // The run, shortened to a few control periods (the rows logged follow the duration).
  afsmc::sim::SimulationConfig& sim = read.scenario.simulation;
  sim.duration_s =
      std::min(sim.duration_s, static_cast<double>(kMaxControlPeriods) * sim.control_period_s);
  std::unique_ptr<afsmc::sim::Run> run;
  try {
    run = afsmc::io::assemble(read);
  } catch (const afsmc::io::ScenarioError& e) {
    note(std::string("read, round trip equal; not assembled: ") + e.what());
    return;  // a value the core rejects, renamed to its key
  }
  const double substeps = std::max(1.0, std::round(sim.control_period_s / sim.step_s));
  const auto periods = static_cast<std::int64_t>(
      std::min(static_cast<double>(kMaxControlPeriods), std::floor(kMaxPlantSteps / substeps)));
  std::int64_t flown = 0;
  while (flown < periods && run->step())
    ++flown;
  note("read, round trip equal, assembled, " + std::to_string(flown) + " control periods flown");
  for (std::size_t c = 0; c < run->channel_count(); ++c)
    (void)run->metrics(c);
  (void)run->status();
  (void)run->trajectory();
}

}  // namespace

int fuzz_one(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (const std::optional<Input> in = split(bytes))
    fuzz_input(*in);
  else
    note("no shipped scenario starts with the @NAME given");
  return 0;
}
