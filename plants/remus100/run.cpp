// The one translation unit that assembles and instantiates the REMUS loop (and solves its trim):
// the tests, timings and studies that fly it include assemble.hpp and compile none of it again.
#include "plants/remus100/assemble.hpp"
#include "plants/remus100/plant.hpp"
#include "plants/remus100/trim_report.hpp"

template class afsmc::sim::SampledLoop<afsmc::plants::remus100::Vehicle,
                                       afsmc::plants::remus100::Autopilot,
                                       afsmc::plants::remus100::NavigationFilter>;

namespace afsmc::plants::remus100 {

namespace {

GaussMarkovParameters process(const ProcessConfig& p, double scale) {
  return {p.mu0,
          scale * p.noise_intensity,
          scale * p.mean,
          scale * p.initial,
          scale * p.minimum,
          scale * p.maximum};
}

}  // namespace

Remus100Coefficients coefficients(const VehicleConfig& v) {
  return renamed("vehicle.coefficients", {}, [&] {
    Remus100Coefficients c;
    for (const auto& [name, value] : v.coefficients)
      set_coefficient(c, name, value);
    return c;
  });
}

OceanCurrentModel current_model(const CurrentConfig& c) {
  return renamed(
      "current",
      {{"speed.noise_intensity", "noise_intensity_mps"},
       {"speed.mean", "mean_mps"},
       {"speed.initial", "initial_mps"},
       {"speed.minimum", "min_mps"},
       {"speed.maximum", "max_mps"},
       {"speed.mu0", "mu0"},
       {"speed", "speed_mps"},
       {"horizontal_angle.noise_intensity", "direction_process.noise_intensity_deg"},
       {"horizontal_angle.mean", "direction_process.mean_deg"},
       {"horizontal_angle.initial", "direction_process.initial_deg"},
       {"horizontal_angle.minimum", "direction_process.min_deg"},
       {"horizontal_angle.maximum", "direction_process.max_deg"},
       {"horizontal_angle.mu0", "direction_process.mu0"},
       {"horizontal_angle", "direction_deg"},
       {"vertical_angle", "vertical_angle_deg"}},
      [&]() -> OceanCurrentModel {
        OceanCurrentModel m = NoCurrent{};
        if (c.model == CurrentModel::constant) {
          m = ConstantCurrent{c.speed_mps, deg2rad(c.direction_deg), deg2rad(c.vertical_angle_deg)};
        } else if (c.model == CurrentModel::gauss_markov) {
          GaussMarkovCurrent g;
          g.speed = process(c.speed, 1.0);
          g.horizontal_angle = c.direction_random
                                   ? CurrentAngle(process(c.direction_process, deg2rad(1.0)))
                                   : CurrentAngle(deg2rad(c.direction_deg));
          g.vertical_angle = deg2rad(c.vertical_angle_deg);
          m = g;
        } else if (c.model != CurrentModel::none)
          throw ParameterError("=current.model", "not a current model");
        validate(m);
        return m;
      });
}

Vehicle make_vehicle(const RemusConfig& c, std::uint64_t seed, double Ts) {
  const VehicleConfig& v = c.vehicle;
  const Remus100Coefficients coefficients_ = coefficients(v);
  Remus100 dynamics = [&] {
    try {
      return Remus100(coefficients_, v.fin_coefficient_factor);
    } catch (const ParameterError& e) {
      const std::string& p = e.parameter();
      throw ParameterError(p == "fin_coefficient_factor" ? "vehicle.fin_coefficient_factor"
                           : p == "mass_matrix"          ? "vehicle.coefficients"
                                                         : "vehicle.coefficients." + p,
                           e.message());
    }
  }();
  FinActuator fins =
      renamed("vehicle",
              {{"amplitude_limit", "fin_limit_deg"},
               {"rate_limit", "fin_rate_limit_deg_s"},
               {"time_constant", "fin_time_constant_s"},
               {"deadband", "fin_deadband_deg"},
               {"quantization", "fin_quantization_deg"}},
              [&] {
                return FinActuator({deg2rad(v.fin_limit_deg), deg2rad(v.fin_rate_limit_deg_s),
                                    v.fin_time_constant_s, deg2rad(v.fin_deadband_deg),
                                    deg2rad(v.fin_quantization_deg)});
              });
  OceanCurrent current(current_model(c.current), seed);
  const SensorsConfig& n = c.sensors;
  SensorNoise sensors = renamed(
      "sensors",
      {{"z", "z_m"},
       {"theta", "theta_deg"},
       {"q", "q_deg_s"},
       {"psi", "psi_deg"},
       {"r", "r_deg_s"},
       {"z_bias", "z_bias_m"},
       {"theta_bias", "theta_bias_deg"},
       {"q_bias", "q_bias_deg_s"},
       {"psi_bias", "psi_bias_deg"},
       {"r_bias", "r_bias_deg_s"},
       {"z_bias_walk", "z_bias_walk_m_sqrt_s"},
       {"theta_bias_walk", "theta_bias_walk_deg_sqrt_s"},
       {"q_bias_walk", "q_bias_walk_deg_s_sqrt_s"},
       {"psi_bias_walk", "psi_bias_walk_deg_sqrt_s"},
       {"r_bias_walk", "r_bias_walk_deg_s_sqrt_s"},
       {"depth_every", "depth_rate_hz"},
       {"attitude_every", "attitude_rate_hz"},
       {"rate_every", "rate_gyro_rate_hz"}},
      [&] {
        SensorNoiseParameters p;
        p.z = n.z_m;
        p.theta = deg2rad(n.theta_deg);
        p.q = deg2rad(n.q_deg_s);
        p.psi = deg2rad(n.psi_deg);
        p.r = deg2rad(n.r_deg_s);
        p.bias = {n.z_bias_m, deg2rad(n.theta_bias_deg), deg2rad(n.q_bias_deg_s),
                  deg2rad(n.psi_bias_deg), deg2rad(n.r_bias_deg_s)};
        p.bias_walk = {n.z_bias_walk_m_sqrt_s, deg2rad(n.theta_bias_walk_deg_sqrt_s),
                       deg2rad(n.q_bias_walk_deg_s_sqrt_s), deg2rad(n.psi_bias_walk_deg_sqrt_s),
                       deg2rad(n.r_bias_walk_deg_s_sqrt_s)};
        p.depth_every = sim::sensor_every(n.depth_rate_hz, Ts);
        p.attitude_every = sim::sensor_every(n.attitude_rate_hz, Ts);
        p.rate_every = sim::sensor_every(n.rate_gyro_rate_hz, Ts);
        return SensorNoise(p, seed, Ts);
      });
  State x0;
  x0 << v.u0_mps, v.v0_mps, v.w0_mps, deg2rad(v.p0_deg_s), deg2rad(v.q0_deg_s), deg2rad(v.r0_deg_s),
      v.x0_m, v.y0_m, v.z0_m, deg2rad(v.phi0_deg), deg2rad(v.theta0_deg), deg2rad(v.psi0_deg);
  return {dynamics, fins, current, sensors, x0};
}

Autopilot make_autopilot(const RemusConfig& c, double Ts) {
  const Remus100Coefficients nominal = coefficients(c.vehicle);
  const double limit = deg2rad(c.vehicle.fin_limit_deg);
  // A law's actuator limit is the fin limit; the nominal models' u0 is the surface's.
  const std::initializer_list<std::pair<std::string_view, std::string_view>> depth_keys{
      {"u0", "surface_u0_mps"}, {"mass matrix", "=vehicle.coefficients"}};
  DepthChannel depth = renamed(kChannelNames[kDepthChannel], depth_keys, [&] {
    try {
      return DepthChannel(c.depth, nominal, limit);
    } catch (const ParameterError& e) {
      if (e.parameter().ends_with(".u_max"))
        throw ParameterError("=vehicle.fin_limit_deg", e.message());
      throw;
    }
  });
  HeadingChannel heading =
      renamed(kChannelNames[kHeadingChannel],
              {{"u0", "=depth.surface_u0_mps"},
               {"mass matrix", "=vehicle.coefficients"},
               {"nomoto", "=vehicle.coefficients"}},
              [&] {
                try {
                  return HeadingChannel(c.heading, nominal, c.depth.surface_u0_mps, limit);
                } catch (const ParameterError& e) {
                  if (e.parameter().ends_with(".u_max"))
                    throw ParameterError("=vehicle.fin_limit_deg", e.message());
                  throw;
                }
              });
  if (c.servo_model.time_constant_s == 0.0) return {std::move(depth), std::move(heading)};
  const ServoModelConfig& m = c.servo_model;
  const ServoCompensatorParameters servo =
      renamed("servo_model",
              {{"time_constant", "time_constant_s"},
               {"filter_frequency", "filter_frequency_rad_s"},
               {"tracking_gain", "tracking_gain_per_s"},
               {"limit", "=vehicle.fin_limit_deg"},
               {"rate_limit", "rate_limit_deg_s"}},
              [&] {
                const ServoCompensatorParameters p{m.time_constant_s, m.filter_frequency_rad_s,
                                                   m.tracking_gain_per_s, limit,
                                                   deg2rad(m.rate_limit_deg_s)};
                p.validate();
                return p;
              });
  return {std::move(depth), std::move(heading), servo, Ts};
}

RemusLoop::References references(const RemusConfig& c) {
  return {renamed("depth.reference", {}, [&] { return to_signal(c.depth.reference, kDepthUnits); }),
          renamed("heading.reference", {},
                  [&] { return to_signal(c.heading.reference, kHeadingUnits); })};
}

NavigationFilter make_navigation(const RemusConfig& c, double Ts) {
  const SensorsConfig& n = c.sensors;
  const int depth = sim::sensor_every(n.depth_rate_hz, Ts),
            attitude = sim::sensor_every(n.attitude_rate_hz, Ts),
            rate = sim::sensor_every(n.rate_gyro_rate_hz, Ts);
  return renamed(
      "estimator", {{"u0", "=depth.surface_u0_mps"}, {"nomoto", "=vehicle.coefficients"}}, [&] {
        return NavigationFilter(c.estimator, coefficients(c.vehicle), c.depth.surface_u0_mps,
                                {depth, attitude, rate, attitude, rate}, Ts);
      });
}

RemusLoop make_loop(const RemusConfig& c, const sim::SimulationConfig& s) {
  const sim::LoopTiming timing = renamed("simulation", {}, [&] { return sim::LoopTiming::of(s); });
  return {make_vehicle(c, static_cast<std::uint64_t>(s.seed), s.control_period_s),
          make_autopilot(c, s.control_period_s), references(c), timing,
          make_navigation(c, s.control_period_s)};
}

std::unique_ptr<sim::Run> make_run(const RemusConfig& c, const sim::SimulationConfig& s) {
  const AcceptanceConfig& a = c.acceptance;
  return std::make_unique<sim::LoopRun<Vehicle, Autopilot, NavigationFilter>>(
      make_loop(c, s),
      sim::AcceptanceSpec{
          {a.depth_tolerance_m, a.heading_tolerance_deg}, a.settle_s, a.hold_s, {}});
}

std::unique_ptr<sim::Run> Remus100Plant::make_run(const Config& c, const sim::SimulationConfig& s) {
  return plants::remus100::make_run(c, s);
}

std::string Remus100Plant::trim(const Config& c) {
  return trim_report(c);
}

}  // namespace afsmc::plants::remus100
