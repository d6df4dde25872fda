// Helpers shared by the plant tests: RK4 (Boost.Odeint) integration of the REMUS plant, a
// minimal PD autopilot that stabilizes the open-loop-unstable vehicle, and reading the CSV.
#pragma once

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "afsmc/math/angle.hpp"
#include "plants/remus100/fin_actuator.hpp"
#include "plants/remus100/remus100.hpp"

namespace plant_test {

using afsmc::plants::remus100::FinVector;
using afsmc::plants::remus100::Remus100;
using afsmc::plants::remus100::State;
using afsmc::plants::remus100::StateIndex;

using Rk4 = boost::numeric::odeint::runge_kutta4<State, double, State, double,
                                                 boost::numeric::odeint::vector_space_algebra>;

//! One RK4 step of h [s] with fins and current held over the step.
inline void rk4_step(Rk4& rk4, const Remus100& plant, State& x, const FinVector& fins,
                     const Eigen::Vector3d& current_ned, double t, double h) {
  rk4.do_step(
      [&](const State& y, State& dydt, double) { dydt = plant.derivative(y, fins, current_ned); },
      x, t, h);
}

//! A test-only PD autopilot holding θ = 0 and ψ = ψ_d with Prestero's fin signs (+δs → nose
//! down, +δr → r < 0), clipped to Prestero's 13.6°. Not a project controller: it only makes the
//! open-loop-unstable plant settle so that steady states can be observed.
inline FinVector pd_autopilot(const State& x, double heading = 0.0) {
  const double limit = afsmc::plants::remus100::kPresteroFinLimit;
  const double ds = 3.0 * x[StateIndex::theta] + 2.0 * x[StateIndex::q];
  const double dr = 3.0 * afsmc::ssa(x[StateIndex::psi] - heading) + 2.0 * x[StateIndex::r];
  return {std::clamp(ds, -limit, limit), std::clamp(dr, -limit, limit)};
}

//! The `value` column of data/remus100-prestero2001.csv by `name`.
inline std::map<std::string, std::string> read_reference_csv() {
  const std::string path = AFSMC_SOURCE_DIR "/data/remus100-prestero2001.csv";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::map<std::string, std::string> values;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string name, value;
    std::getline(row, name, ',');
    std::getline(row, value, ',');
    values[name] = value;
  }
  return values;
}

inline double reference_value(const std::string& name) {
  return std::stod(read_reference_csv().at(name));
}

}  // namespace plant_test
