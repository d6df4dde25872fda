// The simulator and campaigns, end to end (docs/performance.md has the measured figures):
//   - one full plants::remus100::RemusLoop::step() (plant RK4, both controllers, fins, current,
//     sensors, navigation filter, metrics, logging) at h = Ts = 0.01 s on the shipped scenarios
//     — target ≤ 0.7 µs;
//   - the whole paper-disturbed run (200 s, assembled and flown) as simulated seconds per wall
//     second — target ≥ 10 000× real time;
//   - campaign throughput (runs/s) of paper-disturbed on 1 and 2 threads — target speed-up ≥ 1.8×;
//   - how the cost grows with the run length (50, 200, 800 s) and the run count (8, 32, 128).
// Run: build/bin/timing_sim --benchmark_min_time=0.5
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "afsmc/make_run.hpp"
#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_runner.hpp"
#include "afsmc_io/csv_writer.hpp"
#include "afsmc_io/run_outputs.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "plants/remus100/assemble.hpp"

namespace {

std::filesystem::path scenario_path(const char* name) {
  return std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / name;
}

void BM_SimulationStep(benchmark::State& bench, const char* scenario,
                       std::vector<std::string> sets = {}) {
  const afsmc::Scenario s = afsmc::io::load_scenario(scenario_path(scenario), sets);
  auto sim =
      std::make_unique<afsmc::plants::remus100::RemusLoop>(afsmc::plants::remus100::make_loop(
          s.config_of<afsmc::plants::remus100::Remus100Plant>(), s.simulation));
  for (auto _ : bench) {
    if (!sim->step()) {  // once per 20 000 steps: a fresh run, not timed
      bench.PauseTiming();
      sim = std::make_unique<afsmc::plants::remus100::RemusLoop>(afsmc::plants::remus100::make_loop(
          s.config_of<afsmc::plants::remus100::Remus100Plant>(), s.simulation));
      bench.ResumeTiming();
    }
  }
  benchmark::DoNotOptimize(sim->state());
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK_CAPTURE(BM_SimulationStep, paper_disturbed, "paper-disturbed.toml");
BENCHMARK_CAPTURE(BM_SimulationStep, paper_nominal, "paper-nominal.toml");
BENCHMARK_CAPTURE(BM_SimulationStep, robust_disturbed, "robust-disturbed.toml");
// The navigation stage's cost: noisy sensors through the Kalman filters, and raw.
BENCHMARK_CAPTURE(BM_SimulationStep, noisy_sensors_kalman, "noisy-sensors.toml");
BENCHMARK_CAPTURE(BM_SimulationStep, noisy_sensors_complementary, "noisy-sensors.toml",
                  {"estimator.kind=complementary"});
BENCHMARK_CAPTURE(BM_SimulationStep, noisy_sensors_raw, "noisy-sensors.toml",
                  {"estimator.kind=pass_through"});
// The whole flight-ready loop (a 20 Hz period: 5 plant steps, the Kalman filters, the servo
// model), and the same loop at 100 Hz for a per-period comparison with the rows above.
BENCHMARK_CAPTURE(BM_SimulationStep, flight_ready, "flight-ready.toml");
BENCHMARK_CAPTURE(BM_SimulationStep, flight_ready_at_100hz, "flight-ready.toml",
                  {"simulation.control_period_s=0.01", "simulation.computation_delay_s=0.01",
                   "simulation.log_period_s=0.01"});

// One control period of a benchmark plant (docs/plants.md) through the plant-agnostic Run: the
// chain surface on nested duals, the law, the plant's RK4 substeps (10 at step_s = 0.001 s for
// the ball and beam and the cart–pole, 1 for TORA).
void BM_BenchmarkStep(benchmark::State& bench, const char* scenario) {
  const afsmc::Scenario s = afsmc::io::load_scenario(scenario_path(scenario));
  auto sim = afsmc::make_run(s);
  for (auto _ : bench) {
    if (!sim->step()) {  // a fresh run at the end, not timed
      bench.PauseTiming();
      sim = afsmc::make_run(s);
      bench.ResumeTiming();
    }
  }
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK_CAPTURE(BM_BenchmarkStep, ball_beam, "ball-beam.toml");
BENCHMARK_CAPTURE(BM_BenchmarkStep, cart_pole, "cart-pole.toml");
BENCHMARK_CAPTURE(BM_BenchmarkStep, tora, "tora.toml");
// Their flight-ready loops: actuator lag, noisy sensors, the linear Kalman filter.
BENCHMARK_CAPTURE(BM_BenchmarkStep, ball_beam_flight_ready, "ball-beam-flight-ready.toml");
BENCHMARK_CAPTURE(BM_BenchmarkStep, cart_pole_flight_ready, "cart-pole-flight-ready.toml");
BENCHMARK_CAPTURE(BM_BenchmarkStep, tora_flight_ready, "tora-flight-ready.toml");

// A whole run: assemble and fly (its rows go to no sink: the simulation alone). Counter x_realtime:
// simulated seconds per wall second.
void BM_WholeRun(benchmark::State& bench) {
  const double duration = static_cast<double>(bench.range(0));
  const afsmc::Scenario s = afsmc::io::load_scenario(
      scenario_path("paper-disturbed.toml"), {fmt::format("simulation.duration_s={}", duration)});
  for (auto _ : bench) {
    auto sim = afsmc::make_run(s);
    sim->run();
    benchmark::DoNotOptimize(sim->rows());
  }
  bench.counters["x_realtime"] =
      benchmark::Counter(duration, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_WholeRun)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();
// Cost vs run length: linear in the number of steps.
BENCHMARK(BM_WholeRun)
    ->Name("BM_RunLength")
    ->Arg(50)
    ->Arg(800)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Campaign throughput: N runs of paper-disturbed (200 s each, scenario parsed per run, metrics,
// acceptance, envelope samples), on range(1) threads. Counter runs_per_s.
void BM_Campaign(benchmark::State& bench) {
  afsmc::io::CampaignOptions o;
  o.scenario_file = scenario_path("paper-disturbed.toml");
  o.runs = bench.range(0);
  o.sets = {fmt::format("simulation.duration_s={}", bench.range(2))};
  o.vary = {"vehicle.fin_coefficient_factor=uniform(1,2.5)"};
  const afsmc::io::Campaign campaign(o);
  const int threads = static_cast<int>(bench.range(1));
  for (auto _ : bench) {
    auto results = afsmc::io::run_campaign(campaign, {0, campaign.runs()}, {threads});
    benchmark::DoNotOptimize(results.range());
  }
  bench.counters["runs_per_s"] = benchmark::Counter(static_cast<double>(o.runs),
                                                    benchmark::Counter::kIsIterationInvariantRate);
}
// {runs, threads, duration_s}
BENCHMARK(BM_Campaign)
    ->Name("BM_CampaignThroughput")
    ->Args({32, 1, 200})
    ->Args({32, 2, 200})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Cost vs run count, 20 s runs on 2 threads: linear in N plus a fixed start-up.
BENCHMARK(BM_Campaign)
    ->Name("BM_CampaignRunCount")
    ->Args({8, 2, 20})
    ->Args({32, 2, 20})
    ->Args({128, 2, 20})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

namespace {

// trajectory.csv: the writer per row (38 columns of paper-disturbed), against the formatting it
// replaced (fmt's "{}" per number into a growing string) as the reference in the same run.
const afsmc::Trajectory& flown_trajectory() {
  static const auto run = [] {
    auto r = afsmc::io::prepare_run(scenario_path("paper-disturbed.toml"));
    (void)r->record();
    r->run();
    return r;
  }();
  return run->trajectory();
}

//! The writer `afsmc run` streams trajectory.csv through (io::CsvWriter: each row formatted
//! into its 64 KiB buffer), fed the rows of a paper-disturbed run, writing to /dev/null so that
//! the disk is not what is measured.
void BM_TrajectoryCsv(benchmark::State& bench) {
  const afsmc::Trajectory& t = flown_trajectory();
  std::vector<double> row(t.columns());
  for (auto _ : bench) {
    afsmc::io::CsvWriter writer("/dev/null");
    writer.header(t.names());
    for (std::size_t r = 0; r < t.rows(); ++r) {
      for (std::size_t c = 0; c < t.columns(); ++c)
        row[c] = t.at(r, c);
      writer.row(row);
    }
    writer.finish();
  }
  bench.SetItemsProcessed(bench.iterations() * static_cast<std::int64_t>(t.rows()));
}
BENCHMARK(BM_TrajectoryCsv)->Unit(benchmark::kMillisecond);

void BM_TrajectoryCsvFmtReference(benchmark::State& bench) {
  const afsmc::Trajectory& t = flown_trajectory();
  for (auto _ : bench) {
    std::string out;
    out.reserve(t.rows() * t.columns() * 12 + 512);
    for (std::size_t r = 0; r < t.rows(); ++r) {
      for (std::size_t c = 0; c < t.columns(); ++c) {
        if (c) out += ',';
        fmt::format_to(std::back_inserter(out), "{}", t.at(r, c));
      }
      out += '\n';
    }
    benchmark::DoNotOptimize(out);
  }
  bench.SetItemsProcessed(bench.iterations() * static_cast<std::int64_t>(t.rows()));
}
BENCHMARK(BM_TrajectoryCsvFmtReference)->Unit(benchmark::kMillisecond);

}  // namespace

// A --set list override of N piecewise-linear points read with the scenario (linear in N; it
// was quadratic: 20 000 points 60 s).
void BM_ReadListOverride(benchmark::State& bench) {
  const auto n = static_cast<int>(bench.range(0));
  std::string o = "depth.reference.points_m=[";
  for (int i = 0; i < n; ++i)
    o += fmt::format("{}[{}, {}]", i ? ", " : "", i, i % 7 + 0.5);
  o += "]";
  const std::string base = "[depth.reference]\nkind = \"profile\"\n";
  for (auto _ : bench)
    benchmark::DoNotOptimize(afsmc::io::read_scenario(base, "profile.toml", {o}));
  bench.SetComplexityN(n);
}
BENCHMARK(BM_ReadListOverride)
    ->RangeMultiplier(10)
    ->Range(2000, 200000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);
