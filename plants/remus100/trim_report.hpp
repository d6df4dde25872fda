#pragma once

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "afsmc/math/angle.hpp"
#include "afsmc/parameter_error.hpp"
#include "plants/remus100/assemble.hpp"
#include "plants/remus100/config.hpp"
#include "plants/remus100/trim.hpp"

namespace afsmc::plants::remus100 {

//! What `afsmc trim` prints for a scenario of the REMUS: its vehicle's straight-and-level trim
//! (solve_trim on the scenario's coefficients and fin factor), each fin's share of its limit.
//! Throws ParameterError naming the scenario key at fault (e.g. "vehicle.coefficients.B").
[[nodiscard]] inline std::string trim_report(const RemusConfig& c) {
  std::unique_ptr<Remus100> plant;
  try {
    plant = std::make_unique<Remus100>(coefficients(c.vehicle), c.vehicle.fin_coefficient_factor);
  } catch (const ParameterError& e) {
    const std::string& p = e.parameter();
    throw ParameterError(p.starts_with("vehicle.") ? p : "vehicle.coefficients." + p, e.message());
  }
  const TrimResult t = solve_trim(*plant);
  using I = StateIndex;
  const State& x = t.state;
  const double limit = c.vehicle.fin_limit_deg;
  const double ds = rad2deg(t.fins[0]), dr = rad2deg(t.fins[1]);
  std::string out;
  const auto line = [&out](const char* format, auto... values) {
    const int n = std::snprintf(nullptr, 0, format, values...);
    std::string s(static_cast<std::size_t>(n) + 1, '\0');
    (void)std::snprintf(s.data(), s.size(), format, values...);
    s.pop_back();
    out += s;
  };
  line("straight-and-level trim (%s after %d Newton iterations, residual %.1e)\n",
       t.converged ? "converged" : "NOT converged", t.iterations, t.residual);
  line("  u     = %8.4f m/s\n  v     = %8.4f m/s\n  w     = %8.4f m/s\n", x[I::u], x[I::v],
       x[I::w]);
  line("  phi   = %8.3f deg\n  theta = %8.3f deg\n", rad2deg(x[I::phi]), rad2deg(x[I::theta]));
  line("  delta_s = %8.3f deg (%.0f %% of the %.1f deg limit)\n", ds, 100.0 * std::abs(ds) / limit,
       limit);
  line("  delta_r = %8.3f deg (%.0f %% of the limit)\n", dr, 100.0 * std::abs(dr) / limit);
  return out;
}

}  // namespace afsmc::plants::remus100
