// The REMUS 100 plant's hot path: one derivative, one Boost.Odeint RK4 step on the fixed-size
// state (fins and current held), the fin actuator and the ocean current. Targets: ≤ 150 ns per
// derivative, ≤ 1 µs per RK4 step. Run: build/bin/timing_plant
#include <benchmark/benchmark.h>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

#include "afsmc/disturbance/gauss_markov.hpp"
#include "afsmc/disturbance/ocean_current.hpp"
#include "plants/remus100/fin_actuator.hpp"
#include "plants/remus100/remus100.hpp"
#include "plants/remus100/trim.hpp"

namespace {

using afsmc::plants::remus100::FinVector;
using afsmc::plants::remus100::Remus100;
using afsmc::plants::remus100::State;

State cruising_state() {
  State x;
  x << 1.5, 0.02, -0.05, 0.01, -0.02, 0.03, 10.0, -5.0, 8.0, -0.09, -0.05, 0.7;
  return x;
}

void BM_Remus100Derivative(benchmark::State& bench) {
  const Remus100 plant;
  State x = cruising_state();
  const FinVector fins(-0.16, -0.02);
  const Eigen::Vector3d current(0.2, -0.1, 0.01);
  for (auto _ : bench) {
    benchmark::DoNotOptimize(x);
    State dx = plant.derivative(x, fins, current);
    benchmark::DoNotOptimize(dx);
  }
}
BENCHMARK(BM_Remus100Derivative);

void BM_Remus100Rk4Step(benchmark::State& bench) {
  namespace odeint = boost::numeric::odeint;
  const Remus100 plant;
  odeint::runge_kutta4<State, double, State, double, odeint::vector_space_algebra> rk4;
  State x = cruising_state();
  const FinVector fins(-0.16, -0.02);  // the command held over the step (ZOH)
  const Eigen::Vector3d current(0.2, -0.1, 0.01);
  const double h = 0.01;
  double t = 0.0;
  const State start = x;
  long steps = 0;
  for (auto _ : bench) {
    rk4.do_step(
        [&](const State& y, State& dydt, double) { dydt = plant.derivative(y, fins, current); }, x,
        t, h);
    t += h;
    benchmark::DoNotOptimize(x);
    if (++steps == 10000) {  // stay near cruise (the open-loop plant diverges slowly)
      bench.PauseTiming();
      x = start;
      steps = 0;
      bench.ResumeTiming();
    }
  }
}
BENCHMARK(BM_Remus100Rk4Step);

void BM_FinActuatorAdvance(benchmark::State& bench) {
  afsmc::plants::remus100::FinActuatorParameters p;
  p.rate_limit = 0.5;
  p.time_constant = 0.1;
  afsmc::plants::remus100::FinActuator fins(p);
  FinVector command(0.1, -0.1);
  for (auto _ : bench) {
    command = -command;
    benchmark::DoNotOptimize(fins.advance(command, 0.01));
  }
}
BENCHMARK(BM_FinActuatorAdvance);

void BM_GaussMarkovCurrentAdvance(benchmark::State& bench) {
  afsmc::GaussMarkovCurrent model;
  model.speed = afsmc::GaussMarkovParameters::with_stationary_std(0.1, 0.05, 0.3);
  model.speed.minimum = 0.0;
  model.speed.maximum = 0.6;
  model.horizontal_angle = afsmc::GaussMarkovParameters::with_stationary_std(0.05, 0.2, 1.0);
  afsmc::OceanCurrent current(model, 1);
  for (auto _ : bench) {
    current.advance(0.01);
    benchmark::DoNotOptimize(current.velocity_ned());
  }
}
BENCHMARK(BM_GaussMarkovCurrentAdvance);

void BM_Trim(benchmark::State& bench) {
  const Remus100 plant;
  for (auto _ : bench)
    benchmark::DoNotOptimize(afsmc::plants::remus100::solve_trim(plant));
}
BENCHMARK(BM_Trim)->Unit(benchmark::kMicrosecond);

}  // namespace
