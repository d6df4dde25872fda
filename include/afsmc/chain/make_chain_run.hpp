#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/chain/chain_autopilot.hpp"
#include "afsmc/chain/chain_config.hpp"
#include "afsmc/chain/chain_navigation.hpp"
#include "afsmc/chain/chain_plant.hpp"
#include "afsmc/sim/acceptance_monitor.hpp"
#include "afsmc/sim/run.hpp"
#include "afsmc/sim/simulation_config.hpp"

namespace afsmc::chain {

//! How a chain plant's run is named and judged beyond its configuration.
struct ChainRunSpec {
  std::string suffix;     //!< of the law's columns, e.g. "ball"
  std::string x1_column;  //!< the driven output's column, e.g. "alpha"
  std::string s_unit;     //!< the unit of s (of x₁'s rate), e.g. "rad/s"
  ReferenceUnits units;   //!< of the channel's reference
  std::vector<sim::AcceptanceSpec::FinalBound> finals;  //!< end-of-run bounds (may be none)
};

//! Why an AFSMC direction is refused.
[[nodiscard]] inline std::string direction_message(double d) {
  return std::string("must be ") + (d < 0.0 ? "-1" : "1") +
         ": d = sgn(ds/du) of the nominal model at the equilibrium with these surface gains";
}

//! The run of a chain plant B, ready to fly: the true physics flown by the channel's law on the
//! surface of the nominal model. Both are a B (the nominal one's chain model is the surface's).
//! Throws ParameterError naming the scenario key at fault.
template <class B>
[[nodiscard]] std::unique_ptr<sim::Run> make_chain_run(const B& physics, const B& nominal,
                                                       const typename B::State& initial,
                                                       const ChainChannelConfig& channel,
                                                       const ChainAcceptanceConfig& acceptance,
                                                       const sim::SimulationConfig& simulation,
                                                       const ChainRunSpec& spec) {
  const sim::LoopTiming timing =
      renamed("simulation", {}, [&] { return sim::LoopTiming::of(simulation); });
  // The channel's name is its scenario table (B::channel_name, e.g. "position"): one name.
  const std::string table(B::channel_name);
  // The loop around the law: the sensors and the actuator's lag of the true plant, the
  // estimator on the nominal model.
  std::array<double, B::N> sigma{};
  for (std::size_t i = 0; i < channel.sensors.noise.size() && i < sigma.size(); ++i)
    sigma[i] = channel.sensors.noise[i];
  // 0 when 1/rate is no multiple of the control period: ChainSensors names sensors.rate_hz.
  const int every = sim::sensor_every(channel.sensors.rate_hz, simulation.control_period_s);
  ChainPlant<B> plant =
      renamed(table, {{"noise", "sensors.noise"}, {"rate_hz", "sensors.rate_hz"}}, [&] {
        return ChainPlant<B>(
            physics, initial,
            ChainSensors<B::N>(sigma, every, static_cast<std::uint64_t>(simulation.seed)),
            channel.actuator_time_constant_s);
      });
  ChainNavigation<B> navigation = renamed(
      table, {{"process_noise", "estimator.process_noise"}, {"noise", "sensors.noise"}}, [&] {
        if (channel.estimator.kind == ChainEstimatorKind::pass_through) return ChainNavigation<B>();
        return ChainNavigation<B>(nominal, channel.estimator.process_noise, sigma, every,
                                  simulation.control_period_s);
      });
  const double u_max = plant.channel(0).actuator_limit;
  ChainAutopilot<B> autopilot = renamed(table, {}, [&] {
    ChainSurface<B> surface(nominal, surface_gains(channel));
    // d = sgn(∂ṡ/∂u) at the equilibrium, for the laws that take it from the model; the AFSMC's
    // own `direction` must agree (a wrong d drives s away: the run would fail for no reason
    // the scenario states).
    const double gain = surface.evaluate({}, {}).gain;
    const double d = gain < 0.0 ? -1.0 : 1.0;
    require(gain != 0.0, "c", "with these gains the input does not reach ds/dt at the equilibrium");
    if (channel.laws.controller == AfsmcLaw::info.name)
      require(channel.laws.get<AfsmcLaw>().direction == d, "afsmc.direction", direction_message(d));
    return ChainAutopilot<B>(std::move(surface), make_law(channel.laws, {u_max, d}), spec.suffix,
                             spec.x1_column, spec.s_unit);
  });
  ReferenceSignal reference =
      renamed(table + ".reference", {}, [&] { return to_signal(channel.reference, spec.units); });
  using Loop = sim::SampledLoop<ChainPlant<B>, ChainAutopilot<B>, ChainNavigation<B>>;
  using Run = sim::LoopRun<ChainPlant<B>, ChainAutopilot<B>, ChainNavigation<B>>;
  return std::make_unique<Run>(
      Loop(std::move(plant), std::move(autopilot), {std::move(reference)}, timing,
           std::move(navigation)),
      sim::AcceptanceSpec{
          {acceptance.tolerance}, acceptance.settle_s, acceptance.hold_s, spec.finals});
}

}  // namespace afsmc::chain
