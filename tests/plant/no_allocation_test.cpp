// The plant's step path allocates nothing: global operator new is counted around the derivative,
// an Odeint RK4 step, the fin actuator, the Gauss–Markov process and the ocean current. Its own
// executable, linked with tests/support/allocation_counter.cpp.
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <cstdlib>
#include <new>

#include "afsmc/disturbance/gauss_markov.hpp"
#include "afsmc/disturbance/ocean_current.hpp"
#include "allocation_counter.hpp"
#include "plants/remus100/fin_actuator.hpp"
#include "plants/remus100/remus100.hpp"

namespace {

using afsmc::plants::remus100::FinVector;
using afsmc::plants::remus100::State;

void* volatile g_sink = nullptr;  // keeps the probe allocation from being optimized away

TEST(PlantNoAllocation, CounterWorks) {
  EXPECT_GE(allocations_during([] {
              g_sink = ::operator new(16);
              ::operator delete(g_sink);
            }),
            1);
}

TEST(PlantNoAllocation, DerivativeRk4StepActuatorAndCurrent) {
  namespace odeint = boost::numeric::odeint;
  const afsmc::plants::remus100::Remus100 plant({}, 2.0);
  afsmc::plants::remus100::FinActuatorParameters fin_parameters;
  fin_parameters.rate_limit = 0.5;
  fin_parameters.time_constant = 0.1;
  afsmc::plants::remus100::FinActuator fins(fin_parameters);
  afsmc::GaussMarkovCurrent model;
  model.speed = afsmc::GaussMarkovParameters::with_stationary_std(0.1, 0.05, 0.3);
  model.horizontal_angle = afsmc::GaussMarkovParameters::with_stationary_std(0.05, 0.2, 1.0);
  afsmc::OceanCurrent current(model, 9);
  afsmc::GaussMarkov process(afsmc::GaussMarkovParameters::with_stationary_std(1.0, 0.1), 4);
  odeint::runge_kutta4<State, double, State, double, odeint::vector_space_algebra> rk4;
  State x = State::Zero();
  x[0] = 1.5;
  double sink = 0.0;
  const long n = allocations_during([&] {
    for (int k = 0; k < 2000; ++k) {
      const double h = 0.01;
      current.advance(h);
      sink += process.advance(h);
      const FinVector& delta = fins.advance(FinVector(0.1, -0.1), h);
      const Eigen::Vector3d v_c = current.velocity_ned();
      sink += plant.derivative(x, delta, v_c)[4];
      rk4.do_step(
          [&](const State& y, State& dydt, double) { dydt = plant.derivative(y, delta, v_c); }, x,
          k * h, h);
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_TRUE(x.allFinite());
}

}  // namespace
