#pragma once

#include <array>

#include "afsmc/schema/schema.hpp"

namespace afsmc::plants::remus100 {

//! What the autopilots fly on: the measurement itself, or an estimate of it.
enum class NavigationKind { pass_through, complementary, kalman };

inline constexpr std::array kNavigationKindValues{
    NavigationKind::pass_through, NavigationKind::complementary, NavigationKind::kalman};
inline constexpr std::array<schema::Choice, 3> kNavigationKindChoices{{
    {"pass_through", "the autopilots fly on the raw measurement"},
    {"complementary",
     "attitude from the integrated gyros corrected by the AHRS, depth from the "
     "pitch kinematics corrected by the pressure sensor, low-passed rates"},
    {"kalman",
     "a Kalman filter per channel on the nominal reduced models: depth-pitch "
     "(Eq. (71) linearized) and heading (the Nomoto model), each with a disturbance"},
}};
inline constexpr schema::Choices<NavigationKind> kNavigationKinds{kNavigationKindValues,
                                                                  kNavigationKindChoices};

//! [estimator.complementary]: the crossover time constants of the complementary filter.
struct ComplementaryConfig {
  double attitude_time_constant_s = 1.0;
  double depth_time_constant_s = 2.0;
  double rate_time_constant_s = 0.05;

  bool operator==(const ComplementaryConfig&) const = default;
};

inline void describe(schema::Visitor& v, ComplementaryConfig& c) {
  v.number("attitude_time_constant_s", c.attitude_time_constant_s,
           {"s", schema::kPositive,
            "crossover tau of pitch and heading: the AHRS below 1/tau, the integrated gyro above"});
  v.number("depth_time_constant_s", c.depth_time_constant_s,
           {"s", schema::kPositive,
            "tau of the depth filter: the pressure sensor below 1/tau, the pitch kinematics "
            "z' = -u0*sin(theta) + b above (b estimated, critically damped)"});
  v.number("rate_time_constant_s", c.rate_time_constant_s,
           {"s", schema::kNonNegative, "first-order low-pass of the gyro rates; 0 = raw rates"});
}

//! [estimator.kalman]: the noises the Kalman filters assume. The measurement noises are the
//! filter's R (a sensor's data sheet, not the simulated [sensors] values); the process noises
//! its Q: white noise on the pitch and yaw accelerations, and random walks of the disturbances
//! it estimates (the depth rate the design model misses, the pitch and yaw accelerations the
//! nominal models miss).
struct KalmanConfig {
  double z_m = 0.02, theta_deg = 0.1, q_deg_s = 0.2, psi_deg = 0.1, r_deg_s = 0.2;
  double q_process_deg_s_sqrt_s = 0.2;
  double r_process_deg_s_sqrt_s = 0.2;
  double heave_walk_mps_sqrt_s = 0.01;
  double pitch_disturbance_walk_deg_s2_sqrt_s = 2.0;
  double yaw_disturbance_walk_deg_s2_sqrt_s = 2.0;

  bool operator==(const KalmanConfig&) const = default;
};

inline void describe(schema::Visitor& v, KalmanConfig& c) {
  using schema::kPositive;
  const char* r = "measurement noise the filter assumes (its R, standard deviation)";
  v.number("z_m", c.z_m, {"m", kPositive, r});
  v.number("theta_deg", c.theta_deg, {"deg", kPositive, r});
  v.number("q_deg_s", c.q_deg_s, {"deg/s", kPositive, r});
  v.number("psi_deg", c.psi_deg, {"deg", kPositive, r});
  v.number("r_deg_s", c.r_deg_s, {"deg/s", kPositive, r});
  using schema::kNonNegative;
  v.number("q_process_deg_s_sqrt_s", c.q_process_deg_s_sqrt_s,
           {"deg/s/sqrt(s)", kNonNegative, "white noise on the pitch acceleration (its Q)"});
  v.number("r_process_deg_s_sqrt_s", c.r_process_deg_s_sqrt_s,
           {"deg/s/sqrt(s)", kNonNegative, "white noise on the yaw acceleration"});
  v.number("heave_walk_mps_sqrt_s", c.heave_walk_mps_sqrt_s,
           {"m/s/sqrt(s)", kNonNegative,
            "random walk of the depth rate the model z' = -u0*theta misses (heave, current)"});
  v.number("pitch_disturbance_walk_deg_s2_sqrt_s", c.pitch_disturbance_walk_deg_s2_sqrt_s,
           {"deg/s^2/sqrt(s)", kNonNegative,
            "random walk of the pitch acceleration the nominal model misses"});
  v.number("yaw_disturbance_walk_deg_s2_sqrt_s", c.yaw_disturbance_walk_deg_s2_sqrt_s,
           {"deg/s^2/sqrt(s)", kNonNegative,
            "random walk of the yaw acceleration the nominal model misses"});
}

//! [estimator]: the navigation stage between the sensors and the autopilots.
struct NavigationConfig {
  NavigationKind kind = NavigationKind::pass_through;
  ComplementaryConfig complementary;
  KalmanConfig kalman;

  bool operator==(const NavigationConfig&) const = default;
};

inline void describe(schema::Visitor& v, NavigationConfig& c) {
  schema::choice(v, "kind", c.kind, kNavigationKinds,
                 {"", {}, "what the autopilots fly on (the sensors' readings or an estimate)"});
  v.table("complementary", "the complementary filter's time constants",
          [&](schema::Visitor& t) { describe(t, c.complementary); });
  v.table("kalman", "the noises the per-channel Kalman filters assume",
          [&](schema::Visitor& t) { describe(t, c.kalman); });
}

}  // namespace afsmc::plants::remus100
