#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "afsmc/parameter_error.hpp"
#include "afsmc/sim/loop_timing.hpp"
#include "afsmc/sim/run.hpp"
#include "afsmc/sim/sampled_loop.hpp"
#include "plants/remus100/autopilot.hpp"
#include "plants/remus100/config.hpp"
#include "plants/remus100/navigation_filter.hpp"
#include "plants/remus100/remus100_parameters.hpp"
#include "plants/remus100/vehicle.hpp"

//! Assembling a REMUS run from its configuration: the edge where scenario values (degrees, key
//! names) become the plant, the autopilot and the reference signals (SI, radians). Every error
//! is a ParameterError naming the scenario key at fault ("depth.afsmc.alpha1",
//! "vehicle.coefficients.Zuuds", "current.mu0").
// Defined and instantiated once, in run.cpp: the tests and timings that fly the loop compile
// neither the assembly nor the loop again.
extern template class afsmc::sim::SampledLoop<afsmc::plants::remus100::Vehicle,
                                              afsmc::plants::remus100::Autopilot,
                                              afsmc::plants::remus100::NavigationFilter>;

namespace afsmc::plants::remus100 {

using RemusLoop = sim::SampledLoop<Vehicle, Autopilot, NavigationFilter>;

//! The vehicle's coefficients: the canonical set with the [vehicle.coefficients] overrides. The
//! controllers' nominal models use them too; only fin_coefficient_factor is the plant's alone.
[[nodiscard]] Remus100Coefficients coefficients(const VehicleConfig& v);

//! The ocean current of [current] (its random processes validated).
[[nodiscard]] OceanCurrentModel current_model(const CurrentConfig& c);

//! The vehicle at its initial state, from `vehicle`, `current` and `sensors` (random processes
//! seeded with `seed`).
//! Ts: the control period [s] the sensors sample in.
[[nodiscard]] Vehicle make_vehicle(const RemusConfig& c, std::uint64_t seed, double Ts);

//! The depth and heading autopilot, on the nominal coefficients (fin factor 1), at the control
//! period Ts.
[[nodiscard]] Autopilot make_autopilot(const RemusConfig& c, double Ts);

//! The depth and heading references as signals (SI, radians).
[[nodiscard]] RemusLoop::References references(const RemusConfig& c);

//! The navigation stage of [estimator], on the nominal models and the [sensors] rates at the
//! control period Ts.
[[nodiscard]] NavigationFilter make_navigation(const RemusConfig& c, double Ts);

//! The whole run, ready to fly.
[[nodiscard]] RemusLoop make_loop(const RemusConfig& c, const sim::SimulationConfig& s);

//! The run: the loop, judged by the [acceptance] table. Throws ParameterError naming the key at
//! fault.
[[nodiscard]] std::unique_ptr<sim::Run> make_run(const RemusConfig& c,
                                                 const sim::SimulationConfig& s);

}  // namespace afsmc::plants::remus100
