// Controller hot path: one AFSMC channel step (6 rules, the paper's setup), fuzzy inference,
// the pitch surface, the SMC step, and an actuator spectrum over a run. Run: build/bin/timing_core
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "afsmc/control/afsmc_channel.hpp"
#include "afsmc/control/smc_channel.hpp"
#include "afsmc/sim/welch_spectrum.hpp"
#include "afsmc/surface/chain_surface.hpp"
#include "plants/cart_pole/cart_pole.hpp"
#include "plants/remus100/surfaces.hpp"

namespace {

afsmc::AfsmcParameters paper_channel(int rules) {
  afsmc::AfsmcParameters p;
  p.partition = afsmc::GaussianPartition::evenly_spaced(rules, 1.0);
  p.b0 = afsmc::RuleVector::LinSpaced(rules, -0.5, 0.5);
  p.u_max = 0.2374;
  return p;
}

// A slowly varying, bounded sliding variable so that the branch pattern is realistic.
double sample(int k) {
  return 1.2 * std::sin(0.001 * k);
}

void BM_AfsmcStep(benchmark::State& state) {
  afsmc::AfsmcParameters p = paper_channel(static_cast<int>(state.range(0)));
  p.boundary_layer = 0.05;
  afsmc::AfsmcState x = afsmc::initial_state(p);
  int k = 0;
  for (auto _ : state) {
    const auto out = afsmc::step(p, x, sample(k++), 0.01);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_AfsmcStep)->Arg(6)->Arg(12)->Arg(32);

void BM_FiringStrengths(benchmark::State& state) {
  const auto partition = afsmc::GaussianPartition::evenly_spaced(6, 1.0);
  int k = 0;
  for (auto _ : state) {
    auto w = partition.firing_strengths(sample(k++));
    benchmark::DoNotOptimize(w);
  }
}
BENCHMARK(BM_FiringStrengths);

void BM_PitchSurface(benchmark::State& state) {
  const afsmc::LinearSurface surface = afsmc::plants::remus100::pitch_surface(0.15, 1.0, 1.54);
  int k = 0;
  for (auto _ : state) {
    const double z = sample(k++);
    benchmark::DoNotOptimize(
        surface(afsmc::plants::remus100::pitch_errors(10.0, z, 0.0, 0.01 * z, 0.0, 0.0)));
  }
}
BENCHMARK(BM_PitchSurface);

// The cart–pole's nonlinear chain surface (Eqs. (15)–(32)): s, ṡ's drift and gain, e₁, from
// nested duals — what a chain autopilot evaluates once per control period.
void BM_ChainSurfaceCartPole(benchmark::State& state) {
  afsmc::ChainSurfaceGains g;
  g.c = {0.25, 1.0};
  g.k = {5.0};
  const afsmc::ChainSurface<afsmc::plants::cart_pole::CartPole> surface(
      afsmc::plants::cart_pole::CartPole{afsmc::plants::cart_pole::CartPoleParameters{}}, g);
  int k = 0;
  for (auto _ : state) {
    const double x = sample(k++);
    benchmark::DoNotOptimize(surface.evaluate({x, 0.1 * x, 0.05 * x, -0.1 * x}, {1.0, 0.0, 0.0}));
  }
}
BENCHMARK(BM_ChainSurfaceCartPole);

void BM_SmcStep(benchmark::State& state) {
  const afsmc::SmcParameters p{0.1, 0.05, 0.2374};
  afsmc::SmcState x;
  int k = 0;
  for (auto _ : state) {
    const double s = sample(k++);
    benchmark::DoNotOptimize(afsmc::step(p, x, s, {0.3 * s, 1.7}));
  }
}
BENCHMARK(BM_SmcStep);

// One channel's actuator spectrum over a 200 s run at Ts = 0.01 s: 20 001 updates, 18 Welch
// segments of 2048 points (the loop keeps one per channel). Compare with BM_WholeRun/200.
void BM_WelchSpectrum200s(benchmark::State& state) {
  std::vector<double> u(20001);
  for (std::size_t k = 0; k < u.size(); ++k)
    u[k] = 0.2 * std::sin(0.37 * static_cast<double>(k)) + (k % 7 == 0 ? 0.01 : 0.0);
  for (auto _ : state) {
    afsmc::sim::WelchSpectrum w(0.01, 20001);
    for (const double v : u)
      w.update(v);
    benchmark::DoNotOptimize(w.result().psd[3]);
  }
}
BENCHMARK(BM_WelchSpectrum200s)->Unit(benchmark::kMicrosecond);

}  // namespace
