#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "afsmc/disturbance/ocean_current.hpp"
#include "afsmc/math/angle.hpp"
#include "afsmc/sim/channel_spec.hpp"
#include "afsmc/sim/sampled_loop.hpp"
#include "plants/remus100/channel_names.hpp"
#include "plants/remus100/fin_actuator.hpp"
#include "plants/remus100/remus100.hpp"
#include "plants/remus100/sensor_noise.hpp"

namespace afsmc::plants::remus100 {

//! What the dynamics see over one integration step: the actual fins and the current.
struct VehicleInputs {
  FinVector delta;          //!< actual fin deflections [rad]
  Eigen::Vector3d current;  //!< current velocity in NED [m/s], held over the step
};

//! The REMUS 100 as the sampled loop flies it (a sim::Plant): Prestero's 6-DOF dynamics, the fin
//! servos, the ocean current and the sensors the autopilots read. Two channels: depth (z, by the
//! stern planes δs) and heading (ψ, by the rudders δr). The log holds the true state; the
//! autopilots see the measurement (with sensor noise).
class Vehicle {
 public:
  using State = plants::remus100::State;
  using Command = FinVector;  //!< [δs, δr] commanded [rad]
  using Inputs = VehicleInputs;
  using Measurement = plants::remus100::Measurement;
  static constexpr std::size_t channel_count = 2;
  static constexpr std::size_t depth = kDepthChannel, heading = kHeadingChannel;

  Vehicle(Remus100 dynamics, FinActuator fins, OceanCurrent current, const SensorNoise& sensors,
          State initial)
      : dynamics_(std::move(dynamics)),
        fins_(std::move(fins)),
        current_(std::move(current)),
        sensors_(sensors),
        initial_(std::move(initial)) {
    const double limit = fins_.parameters().amplitude_limit;
    channels_[depth] = {
        std::string(kChannelNames[depth]), "z", "z_ref", "delta_s", "m", false, limit};
    channels_[heading] = {
        std::string(kChannelNames[heading]), "psi", "psi_ref", "delta_r", "rad", true, limit};
  }

  [[nodiscard]] State initial_state() const { return initial_; }

  //! The fins move toward the command over h; the current is the one at the step's start, then
  //! advances by h.
  Inputs actuate(const Command& command, double h) noexcept {
    Inputs in{fins_.advance(command, h), current_.velocity_ned()};
    current_.advance(h);
    return in;
  }

  void derivative(const State& x, const Inputs& in, State& dx) const noexcept {
    dx = dynamics_.derivative(x, in.delta, in.current);
  }

  //! The sensors' readings and the fins' positions.
  [[nodiscard]] Measurement measure(const State& x) noexcept {
    Measurement m = sensors_.measure({x[StateIndex::z], x[StateIndex::theta], x[StateIndex::q],
                                      x[StateIndex::psi], x[StateIndex::r]});
    m.delta_s = fins_.actual()[FinIndex::stern];
    m.delta_r = fins_.actual()[FinIndex::rudder];
    return m;
  }

  [[nodiscard]] const sim::ChannelSpec& channel(std::size_t c) const { return channels_[c]; }
  [[nodiscard]] double output(const State& x, std::size_t c) const noexcept {
    return c == depth ? x[StateIndex::z] : x[StateIndex::psi];
  }
  [[nodiscard]] double actuator(std::size_t c) const noexcept {
    return fins_.actual()[c == depth ? FinIndex::stern : FinIndex::rudder];
  }

  //! A body velocity beyond 20 m/s, a rate beyond 20 rad/s, or |θ| beyond 85° (Euler angles near
  //! their singularity) ends a run.
  [[nodiscard]] const char* divergence(const State& x) const noexcept {
    if (x.head<3>().cwiseAbs().maxCoeff() > 20.0) return "a body velocity exceeds 20 m/s";
    if (x.segment<3>(3).cwiseAbs().maxCoeff() > 20.0) return "a body rate exceeds 20 rad/s";
    if (std::abs(x[StateIndex::theta]) > deg2rad(85.0))
      return "|pitch| exceeds 85 deg (Euler angles near their singularity)";
    return nullptr;
  }

  void columns(std::vector<std::string>& names) const {
    for (const char* n :
         {"x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r", "delta_s", "delta_r",
          "delta_s_cmd", "delta_r_cmd", "current_n", "current_e", "current_d"})
      names.emplace_back(n);
  }
  void disturbance_columns(std::vector<std::string>& names) const {
    for (const char* n : {"current_n", "current_e", "current_d"})
      names.emplace_back(n);
  }
  //! Its columns in words, symbols and SI units (sim::ColumnInfo), in the order of columns().
  void column_info(std::vector<sim::ColumnInfo>& info) const {
    info.insert(info.end(), {{"x", "north position", "x", "m"},
                             {"y", "east position", "y", "m"},
                             {"z", "depth", "z", "m"},
                             {"phi", "roll", "φ", "rad"},
                             {"theta", "pitch", "θ", "rad"},
                             {"psi", "heading", "ψ", "rad"},
                             {"u", "surge velocity", "u", "m/s"},
                             {"v", "sway velocity", "v", "m/s"},
                             {"w", "heave velocity", "w", "m/s"},
                             {"p", "roll rate", "p", "rad/s"},
                             {"q", "pitch rate", "q", "rad/s"},
                             {"r", "yaw rate", "r", "rad/s"},
                             {"delta_s", "stern planes", "δ_s", "rad"},
                             {"delta_r", "rudders", "δ_r", "rad"},
                             {"delta_s_cmd", "stern planes commanded", "δ_{s,c}", "rad"},
                             {"delta_r_cmd", "rudders commanded", "δ_{r,c}", "rad"},
                             {"current_n", "current north", "V_{c,N}", "m/s"},
                             {"current_e", "current east", "V_{c,E}", "m/s"},
                             {"current_d", "current down", "V_{c,D}", "m/s"}});
  }
  void log(const State& x, const Command& command, double*& row) const noexcept {
    for (Eigen::Index i = 6; i < 12; ++i)
      *row++ = x[i];  // x y z φ θ ψ
    for (Eigen::Index i = 0; i < 6; ++i)
      *row++ = x[i];  // u v w p q r
    const FinVector& delta = fins_.actual();
    *row++ = delta[FinIndex::stern];
    *row++ = delta[FinIndex::rudder];
    *row++ = command[FinIndex::stern];
    *row++ = command[FinIndex::rudder];
    const Eigen::Vector3d& c = current_.velocity_ned();
    *row++ = c[0];
    *row++ = c[1];
    *row++ = c[2];
  }

  [[nodiscard]] const Remus100& dynamics() const noexcept { return dynamics_; }
  [[nodiscard]] const FinActuator& fins() const noexcept { return fins_; }
  [[nodiscard]] const OceanCurrent& current() const noexcept { return current_; }

 private:
  Remus100 dynamics_;
  FinActuator fins_;
  OceanCurrent current_;
  SensorNoise sensors_;
  State initial_;
  std::array<sim::ChannelSpec, channel_count> channels_;
};

static_assert(sim::Plant<Vehicle>);

}  // namespace afsmc::plants::remus100
