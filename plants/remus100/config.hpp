#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "afsmc/laws/builtin_laws.hpp"
#include "afsmc/reference/reference_config.hpp"
#include "afsmc/schema/acceptance_window.hpp"
#include "afsmc/schema/schema.hpp"
#include "plants/remus100/channel_names.hpp"
#include "plants/remus100/fin_servo_parameters.hpp"
#include "plants/remus100/navigation_config.hpp"
#include "plants/remus100/remus100_coefficients.hpp"

//! The REMUS 100 application as a scenario states it: the vehicle, the current, the sensors, the
//! depth and heading channels and the acceptance. Plain values in the units their keys name
//! (`_deg`, `_m`, `_s`, …; a key without a suffix is SI or radian); each key is declared once,
//! in the describe() below its struct, with its unit, accepted values and doc (docs/scenarios.md
//! is generated from these). Converting to SI happens when the run is assembled
//! (remus/assemble.hpp), so writing the struct back reproduces the run bit for bit. Defaults are
//! the project's choices where the paper is silent (docs/scenarios.md justifies each).
namespace afsmc::plants::remus100 {

struct VehicleConfig {
  double u0_mps = 1.54, v0_mps = 0.0, w0_mps = 0.0;
  double p0_deg_s = 0.0, q0_deg_s = 0.0, r0_deg_s = 0.0;
  double x0_m = 0.0, y0_m = 0.0, z0_m = 0.0;
  double phi0_deg = 0.0, theta0_deg = 0.0, psi0_deg = 0.0;
  // The fin servo's keys in degrees: FinActuatorParameters' defaults, converted (declared there).
  double fin_limit_deg = rad2deg(FinActuatorParameters{}.amplitude_limit);
  double fin_rate_limit_deg_s = rad2deg(FinActuatorParameters{}.rate_limit);
  double fin_time_constant_s = FinActuatorParameters{}.time_constant;
  double fin_deadband_deg = rad2deg(FinActuatorParameters{}.deadband);
  double fin_quantization_deg = rad2deg(FinActuatorParameters{}.quantization);
  double fin_coefficient_factor = 1.0;
  std::vector<std::pair<std::string, double>> coefficients;  //!< [vehicle.coefficients]

  bool operator==(const VehicleConfig&) const = default;
};

//! The names a [vehicle.coefficients] table accepts: every coefficient of the CSV.
[[nodiscard]] inline const std::vector<std::string_view>& coefficient_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> n;
    n.reserve(kRemus100Fields.size());
    for (const auto& f : kRemus100Fields)
      n.push_back(f.name);
    return n;
  }();
  return names;
}

inline void describe(schema::Visitor& v, VehicleConfig& c) {
  using schema::kAnyFinite;
  v.number("u0_mps", c.u0_mps, {"m/s", kAnyFinite, "initial surge u"});
  v.number("v0_mps", c.v0_mps, {"m/s", kAnyFinite, "initial sway v"});
  v.number("w0_mps", c.w0_mps, {"m/s", kAnyFinite, "initial heave w"});
  v.number("p0_deg_s", c.p0_deg_s, {"deg/s", kAnyFinite, "initial roll rate p"});
  v.number("q0_deg_s", c.q0_deg_s, {"deg/s", kAnyFinite, "initial pitch rate q"});
  v.number("r0_deg_s", c.r0_deg_s, {"deg/s", kAnyFinite, "initial yaw rate r"});
  v.number("x0_m", c.x0_m, {"m", kAnyFinite, "initial north position"});
  v.number("y0_m", c.y0_m, {"m", kAnyFinite, "initial east position"});
  v.number("z0_m", c.z0_m, {"m", kAnyFinite, "initial depth (positive down)"});
  v.number("phi0_deg", c.phi0_deg, {"deg", schema::in_open(-90, 90), "initial roll"});
  v.number("theta0_deg", c.theta0_deg, {"deg", schema::in_open(-90, 90), "initial pitch"});
  v.number("psi0_deg", c.psi0_deg, {"deg", kAnyFinite, "initial heading"});
  v.number("fin_limit_deg", c.fin_limit_deg,
           {"deg",
            {0.0, 90.0, true, false, false},
            "amplitude limit of every fin, commands and servos, in degrees (Prestero: 13.6°, "
            "0.237 rad); below 1° it is taken for radians and refused"});
  v.number("fin_rate_limit_deg_s", c.fin_rate_limit_deg_s,
           {"deg/s", schema::kNonNegative, "fin servo rate limit; 0 = none"});
  v.number("fin_time_constant_s", c.fin_time_constant_s,
           {"s", schema::kNonNegative, "first-order fin servo lag; 0 = none"});
  v.number("fin_deadband_deg", c.fin_deadband_deg,
           {"deg", schema::kNonNegative,
            "fin servo deadband: a position error within it is not corrected; 0 = none"});
  v.number("fin_quantization_deg", c.fin_quantization_deg,
           {"deg", schema::kNonNegative, "fin encoder step: commands rounded to it; 0 = none"});
  v.check(!(c.fin_limit_deg > 0.0 && c.fin_limit_deg < 1.0), "fin_limit_deg",
          "is below 1°: a limit given in radians? Give it in degrees (13.6° is 0.237 rad)");
  v.check(c.fin_deadband_deg < c.fin_limit_deg, "fin_deadband_deg",
          "must be below fin_limit_deg = " + schema::shortest(c.fin_limit_deg));
  v.check(c.fin_quantization_deg < c.fin_limit_deg, "fin_quantization_deg",
          "must be below fin_limit_deg = " + schema::shortest(c.fin_limit_deg));
  v.number("fin_coefficient_factor", c.fin_coefficient_factor,
           {"1", schema::kPositive,
            "plant-only factor on Yuudr, Zuuds, Muuds, Nuudr (the paper's +100 % = 2); the "
            "controllers' nominal models keep 1"});
  v.named_numbers("coefficients", c.coefficients, coefficient_names(),
                  "REMUS 100 coefficient (names as in data/remus100-prestero2001.csv)",
                  {"SI", schema::kAnyFinite,
                   "REMUS 100 coefficients and parameters by name, overriding the canonical set "
                   "(names as in data/remus100-prestero2001.csv)"});
}

//! A Gauss–Markov process as the scenario states it (units: those of the quantity).
struct ProcessConfig {
  double mu0 = 0.0;
  double noise_intensity = 0.0;
  double mean = 0.0;
  double initial = 0.0;
  double minimum = -schema::kInf;
  double maximum = schema::kInf;

  bool operator==(const ProcessConfig&) const = default;
};

//! Declares a process's keys, each with the unit suffix `unit` ("mps", "deg").
inline void describe(schema::Visitor& v, ProcessConfig& p, std::string_view unit,
                     std::string_view unit_name, std::string_view defaults_from = {}) {
  const auto key = [&](std::string_view base) {
    return std::string(base) + "_" + std::string(unit);
  };
  const std::string noise = key("noise_intensity"), mean = key("mean"), initial = key("initial"),
                    min = key("min"), max = key("max");
  v.number("mu0", p.mu0, {"1/s", schema::kNonNegative, "mu0 of Eq. (87): the relaxation rate"});
  v.number(noise, p.noise_intensity,
           {unit_name, schema::kNonNegative, "intensity sigma_w of the white noise, per sqrt(s)"});
  v.number(mean, p.mean, {unit_name, schema::kAnyFinite, "level it relaxes to", defaults_from});
  v.number(initial, p.initial, {unit_name, schema::kAnyFinite, "value at t = 0", defaults_from});
  v.number(min, p.minimum, {unit_name, schema::kExtended, "lower saturation (Fig. 1)"});
  v.number(max, p.maximum, {unit_name, schema::kExtended, "upper saturation"});
  v.check(!(p.minimum > p.maximum), min, "must be <= " + max);
  v.check(p.initial >= p.minimum && p.initial <= p.maximum, initial,
          "must lie within [" + min + ", " + max + "]");
}

enum class CurrentModel { none, constant, gauss_markov };
inline constexpr std::array kCurrentModelValues{CurrentModel::none, CurrentModel::constant,
                                                CurrentModel::gauss_markov};
inline constexpr std::array<schema::Choice, 3> kCurrentModelChoices{{
    {"none", "still water"},
    {"constant", "a constant current"},
    {"gauss_markov", "the paper's Eq. (87): a saturated first-order Gauss-Markov speed"},
}};
inline constexpr schema::Choices<CurrentModel> kCurrentModels{kCurrentModelValues,
                                                              kCurrentModelChoices};

struct CurrentConfig {
  CurrentModel model = CurrentModel::none;
  double speed_mps = 0.0;
  ProcessConfig speed;
  double direction_deg = 0.0;
  double vertical_angle_deg = 0.0;
  bool direction_random = false;  //!< [current.direction_process] given
  ProcessConfig direction_process;

  bool operator==(const CurrentConfig&) const = default;
};

inline void describe(schema::Visitor& v, CurrentConfig& c) {
  schema::choice(v, "model", c.model, kCurrentModels, {"", {}, "the current model"});
  const CurrentModel m = c.model;
  v.when(m == CurrentModel::constant, R"(model = "constant")", [&] {
    v.number("speed_mps", c.speed_mps, {"m/s", schema::kNonNegative, "speed V_c"});
  });
  v.when(m == CurrentModel::gauss_markov, R"(model = "gauss_markov")",
         [&] { describe(v, c.speed, "mps", "m/s"); });
  v.when(m != CurrentModel::none, R"(model = "constant" or "gauss_markov")", [&] {
    v.number("direction_deg", c.direction_deg,
             {"deg", schema::kAnyFinite, "azimuth it flows toward, from north, positive east"});
    v.number("vertical_angle_deg", c.vertical_angle_deg,
             {"deg", schema::kAnyFinite, "angle below the horizontal"});
  });
  v.when(m == CurrentModel::gauss_markov, R"(model = "gauss_markov")", [&] {
    v.optional_table("direction_process", c.direction_random,
                     "the azimuth as its own Gauss-Markov process (absent: fixed at direction_deg)",
                     [&](schema::Visitor& t) {
                       describe(t, c.direction_process, "deg", "deg", "current.direction_deg");
                     });
  });
}

//! [sensors]: standard deviations of the Gaussian white noise on what the autopilots measure.
struct SensorsConfig {
  double z_m = 0.0, theta_deg = 0.0, q_deg_s = 0.0, psi_deg = 0.0, r_deg_s = 0.0;
  double z_bias_m = 0.0, theta_bias_deg = 0.0, q_bias_deg_s = 0.0, psi_bias_deg = 0.0,
         r_bias_deg_s = 0.0;
  double z_bias_walk_m_sqrt_s = 0.0, theta_bias_walk_deg_sqrt_s = 0.0,
         q_bias_walk_deg_s_sqrt_s = 0.0, psi_bias_walk_deg_sqrt_s = 0.0,
         r_bias_walk_deg_s_sqrt_s = 0.0;
  double depth_rate_hz = 0.0, attitude_rate_hz = 0.0, rate_gyro_rate_hz = 0.0;  // 0: every period

  bool operator==(const SensorsConfig&) const = default;
};

inline void describe(schema::Visitor& v, SensorsConfig& c) {
  using schema::kNonNegative;
  v.number("z_m", c.z_m, {"m", kNonNegative, "depth noise (standard deviation; 0 = exact)"});
  v.number("theta_deg", c.theta_deg, {"deg", kNonNegative, "pitch noise"});
  v.number("q_deg_s", c.q_deg_s, {"deg/s", kNonNegative, "pitch-rate noise"});
  v.number("psi_deg", c.psi_deg, {"deg", kNonNegative, "heading noise"});
  v.number("r_deg_s", c.r_deg_s, {"deg/s", kNonNegative, "yaw-rate noise"});
  const schema::Bound any = schema::kAnyFinite;
  v.number("z_bias_m", c.z_bias_m, {"m", any, "depth sensor bias at t = 0"});
  v.number("theta_bias_deg", c.theta_bias_deg, {"deg", any, "pitch bias at t = 0"});
  v.number("q_bias_deg_s", c.q_bias_deg_s, {"deg/s", any, "pitch-rate gyro bias at t = 0"});
  v.number("psi_bias_deg", c.psi_bias_deg, {"deg", any, "heading bias at t = 0"});
  v.number("r_bias_deg_s", c.r_bias_deg_s, {"deg/s", any, "yaw-rate gyro bias at t = 0"});
  const char* walk = "bias random walk: b grows by this·sqrt(dt)·N(0, 1) per sample; 0 = constant";
  v.number("z_bias_walk_m_sqrt_s", c.z_bias_walk_m_sqrt_s, {"m/sqrt(s)", kNonNegative, walk});
  v.number("theta_bias_walk_deg_sqrt_s", c.theta_bias_walk_deg_sqrt_s,
           {"deg/sqrt(s)", kNonNegative, walk});
  v.number("q_bias_walk_deg_s_sqrt_s", c.q_bias_walk_deg_s_sqrt_s,
           {"deg/s/sqrt(s)", kNonNegative, walk});
  v.number("psi_bias_walk_deg_sqrt_s", c.psi_bias_walk_deg_sqrt_s,
           {"deg/sqrt(s)", kNonNegative, walk});
  v.number("r_bias_walk_deg_s_sqrt_s", c.r_bias_walk_deg_s_sqrt_s,
           {"deg/s/sqrt(s)", kNonNegative, walk});
  const char* rate = "; its period an integer multiple of the control period; 0 = every period";
  v.number("depth_rate_hz", c.depth_rate_hz,
           {"Hz", kNonNegative, std::string("pressure depth sensor's sample rate") + rate});
  v.number("attitude_rate_hz", c.attitude_rate_hz,
           {"Hz", kNonNegative, std::string("attitude (AHRS: pitch, heading) sample rate") + rate});
  v.number("rate_gyro_rate_hz", c.rate_gyro_rate_hz,
           {"Hz", kNonNegative, std::string("rate gyros' (q, r) sample rate") + rate});
}

//! The outer loop of a successive-loop depth autopilot (depth → θ_d → fin; Prestero 2001, Fig.
//! 9-8): θ_d = clamp(γ·(z̃ + k_z·∫z̃ dt), ±theta_max), keys of the pid and integral_smc tables.
struct SuccessiveLoopConfig {
  double gamma = -0.772;
  double outer_integral_gain = 0.0;
  double theta_max_deg = 20.0;

  bool operator==(const SuccessiveLoopConfig&) const = default;
};

inline void describe(schema::Visitor& v, SuccessiveLoopConfig& c) {
  v.number("gamma", c.gamma,
           {"rad/m",
            {-schema::kInf, 0.0, false, true, false},
            "outer-loop gain gamma < 0: theta_d = gamma*(z_d - z) pitches the nose down above "
            "the depth (Prestero: -0.772)"});
  v.number("outer_integral_gain", c.outer_integral_gain,
           {"1/s", schema::kNonNegative, "k_z of the outer loop's integral; 0 = none"});
  v.number("theta_max_deg", c.theta_max_deg, {"deg", schema::in_open(0, 90), "bound on |theta_d|"});
}

//! [depth]: the depth (pitch) channel.
struct DepthConfig {
  ReferenceConfig reference = constant_reference(10.0);
  double k1 = 0.15;
  double k2 = 1.0;
  double surface_u0_mps = 1.54;
  double integral_gain = 0.0;
  double integral_limit_deg = 10.0;
  double pitch_limit_deg = 0.0;
  ChannelLawConfig laws = [] {
    ChannelLawConfig l;
    l.get<PidLaw>() = {10.345, 0.21, schema::kInf};  // Prestero, thesis Fig. 9-5
    l.get<IntegralSmcLaw>() = {2.0, 2.0, 0.05, 0.1, true};
    return l;
  }();
  //! The outer loop of each attitude law (pid, integral_smc, registered ones), by law name.
  std::vector<std::pair<std::string, SuccessiveLoopConfig>> outer_loops = [] {
    std::vector<std::pair<std::string, SuccessiveLoopConfig>> o{
        {"pid", {}}, {"integral_smc", {-0.3, 0.05, 20.0}}};
    for (const auto& e : LawRegistry::instance().entries())
      if (e.info->kind == LawKind::attitude)
        o.emplace_back(std::string(e.info->name), SuccessiveLoopConfig{});
    return o;
  }();

  [[nodiscard]] SuccessiveLoopConfig* outer_loop(std::string_view law) {
    for (auto& [name, config] : outer_loops)
      if (name == law) return &config;
    return nullptr;
  }
  [[nodiscard]] const SuccessiveLoopConfig* outer_loop(std::string_view law) const {
    for (const auto& [name, config] : outer_loops)
      if (name == law) return &config;
    return nullptr;
  }

  bool operator==(const DepthConfig&) const = default;
};

inline constexpr ReferenceUnits kDepthUnits{"m", "m_s", "m_s2", 1.0};
inline constexpr ReferenceUnits kHeadingUnits{"deg", "deg_s", "deg_s2", 0.017453292519943295};

inline void describe(schema::Visitor& v, DepthConfig& d) {
  describe_reference(v, d.reference, kDepthUnits, kChannelNames[kDepthChannel]);
  v.number("k1", d.k1, {"1/m·rad", schema::kPositive, "backstepping gain k1 of Eq. (80)"});
  v.number("k2", d.k2, {"1/s", schema::kPositive, "backstepping gain k2 of Eq. (80)"});
  v.number(
      "surface_u0_mps", d.surface_u0_mps,
      {"m/s", schema::kPositive, "u0 of Eq. (80) and of the nominal models", "vehicle.u0_mps"});
  v.number("integral_gain", d.integral_gain,
           {"rad/(m·s)", schema::kNonNegative,
            "beyond the paper: theta_d = -k_I * integral of z error in Eq. (80); 0 = off"});
  v.number("integral_limit_deg", d.integral_limit_deg,
           {"deg", schema::in_half_open(0, 90), "anti-windup clamp of the integral's theta_d"});
  v.number("pitch_limit_deg", d.pitch_limit_deg,
           {"deg", schema::in_half_open(0, 90),
            "beyond the paper: the pitch Eq. (80) asks for is limited to this; 0 = off"});
  describe_laws(v, d.laws, "the depth channel's law", [&](const LawInfo& info, schema::Visitor& t) {
    if (info.kind != LawKind::attitude) return;
    if (SuccessiveLoopConfig* o = d.outer_loop(info.name)) describe(t, *o);
  });
}

//! [heading]: the heading (yaw) channel.
struct HeadingConfig {
  ReferenceConfig reference = constant_reference(30.0);
  double lambda = 1.0;
  ChannelLawConfig laws = [] {
    ChannelLawConfig l;
    l.get<AfsmcLaw>().alpha1 = 9.0;     // Section 5.1: steering alpha1 = 9, alpha2 = 8
    l.get<PidLaw>() = {2.8, 1.5, 8.0};  // pole placement on the Nomoto model
    return l;
  }();

  bool operator==(const HeadingConfig&) const = default;
};

inline void describe(schema::Visitor& v, HeadingConfig& h) {
  describe_reference(v, h.reference, kHeadingUnits, kChannelNames[kHeadingChannel]);
  v.number("lambda", h.lambda, {"1/s", schema::kPositive, "lambda of Eq. (86)"});
  describe_laws(v, h.laws, "the heading channel's law", [](const LawInfo&, schema::Visitor&) {});
}

//! [acceptance]: what a run must do to pass.
struct AcceptanceConfig {
  double depth_tolerance_m = 0.5;
  double heading_tolerance_deg = 1.0;
  double settle_s = schema::kInf;
  double hold_s = 50.0;  // a quarter of the paper's 200 s runs

  bool operator==(const AcceptanceConfig&) const = default;
};

inline void describe(schema::Visitor& v, AcceptanceConfig& a) {
  v.number("depth_tolerance_m", a.depth_tolerance_m,
           {"m", schema::kPositive, "|z_ref - z| allowed once settled"});
  v.number("heading_tolerance_deg", a.heading_tolerance_deg,
           {"deg", schema::kPositive, "|ssa(psi_ref - psi)| allowed once settled"});
  schema::describe_acceptance_window(v, a.settle_s, a.hold_s);
}

//! [servo_model]: what the autopilot assumes of the fin servos, to carry its design through them
//! (docs/control.md, "Through the servo"). Off unless time_constant_s > 0.
struct ServoModelConfig {
  double time_constant_s = 0.0;
  double filter_frequency_rad_s = 40.0;
  double tracking_gain_per_s = 1.0;
  double rate_limit_deg_s = 0.0;

  bool operator==(const ServoModelConfig&) const = default;
};

inline void describe(schema::Visitor& v, ServoModelConfig& c) {
  v.number("time_constant_s", c.time_constant_s,
           {"s", schema::kNonNegative,
            "T of the servo model T*delta' = delta_c - delta the autopilot designs through; 0 = "
            "it assumes ideal fins (the laws' output is the command)"});
  v.number("filter_frequency_rad_s", c.filter_frequency_rad_s,
           {"rad/s", schema::kPositive,
            "natural frequency of the critically damped command filter on the laws' output"});
  v.number("tracking_gain_per_s", c.tracking_gain_per_s,
           {"1/s", schema::kPositive,
            "k_delta: the servo's position error to the filtered command decays at this rate"});
  v.number("rate_limit_deg_s", c.rate_limit_deg_s,
           {"deg/s", schema::kNonNegative,
            "rate limit of the command filter (what the autopilot asks of the servo); 0 = none"});
}

//! Everything a REMUS 100 run needs beyond the simulation's timing.
struct RemusConfig {
  VehicleConfig vehicle;
  CurrentConfig current;
  SensorsConfig sensors;
  DepthConfig depth;
  HeadingConfig heading;
  AcceptanceConfig acceptance;
  NavigationConfig estimator{};
  ServoModelConfig servo_model{};

  bool operator==(const RemusConfig&) const = default;
};

inline void describe(schema::Visitor& v, RemusConfig& c) {
  v.table("vehicle", "the REMUS 100: initial state, fins, model error, coefficients",
          [&](schema::Visitor& t) { describe(t, c.vehicle); });
  v.table("current", "the ocean current, Eq. (87)",
          [&](schema::Visitor& t) { describe(t, c.current); });
  v.table("sensors", "measurement noise of the autopilots' inputs",
          [&](schema::Visitor& t) { describe(t, c.sensors); });
  v.table("estimator", "the navigation stage between the sensors and the autopilots",
          [&](schema::Visitor& t) { describe(t, c.estimator); });
  v.table("servo_model", "what the autopilot assumes of the fin servos",
          [&](schema::Visitor& t) { describe(t, c.servo_model); });
  v.table(kChannelNames[kDepthChannel], "the depth channel: reference, surface Eq. (80), law",
          [&](schema::Visitor& t) { describe(t, c.depth); });
  v.table(kChannelNames[kHeadingChannel], "the heading channel: reference, surface Eq. (86), law",
          [&](schema::Visitor& t) { describe(t, c.heading); });
  // Across tables: a fixed command within the fins' limit (checked whether it flies or not).
  for (const auto& [key, laws] : {std::pair{"depth.fixed.command", &c.depth.laws},
                                  std::pair{"heading.fixed.command", &c.heading.laws}})
    v.check(std::abs(laws->get<FixedLaw>().command) <= c.vehicle.fin_limit_deg, key,
            "exceeds the fin limit vehicle.fin_limit_deg = " +
                schema::shortest(c.vehicle.fin_limit_deg));
  v.table("acceptance", "what a run must do to pass",
          [&](schema::Visitor& t) { describe(t, c.acceptance); });
}

}  // namespace afsmc::plants::remus100
