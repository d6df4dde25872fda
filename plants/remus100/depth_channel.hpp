#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "afsmc/control/conditional_integrator.hpp"
#include "afsmc/laws/logged_law.hpp"
#include "afsmc/math/angle.hpp"
#include "afsmc/reference/reference_signal.hpp"
#include "plants/remus100/config.hpp"
#include "plants/remus100/depth_outer_loop.hpp"
#include "plants/remus100/reduced_pitch_model.hpp"
#include "plants/remus100/sensor_noise.hpp"
#include "plants/remus100/surfaces.hpp"

namespace afsmc::plants::remus100 {

//! The REMUS depth channel: depth z is under-actuated, reached through the pitch θ that the stern
//! planes δs drive (the paper's Section 4.3). Every law gets the pitch command of one outer loop,
//! θ_d = θ_loop + θ_ff, where θ_ff = −ż_d/u0 makes the design model ż = −u0·θ (Eq. (71)) follow
//! a moving reference (Eq. (74) with ż_d ≠ 0; zero for a constant depth, as in the paper; its
//! rate −z̈_d/u0 enters the nominal model only), q_d = q_loop, and θ_loop is
//!  - for sliding laws (AFSMC, SMC, …), in the surface Eq. (80) s_p = q̃ + (k2 + k1·u0)·θ̃ −
//!    k1·k2·z̃: θ_loop = 0 as in the paper, or, beyond it, θ_loop = −k_I·∫z̃ dt (integral_gain),
//!    clamped at ±integral_limit (q_loop = θ̇_loop, 0 at the clamp); the pitch limit saturates z̃
//!    in Eq. (80) at pitch_limit·(k2 + k1·u0)/(k1·k2), so that s_p = 0 asks for |θ| ≤ the limit;
//!  - for attitude laws (PID, integral SMC: Prestero's successive loops), θ_loop =
//!    clamp(γ·(z̃ + k_z·∫z̃ dt), ±θ_max) (depth_outer_loop.hpp), the inner law tracking it
//!    with the error θ_d − θ (θ̇_d neglected).
//! Both integrals are ConditionalIntegrators (one anti-windup: clamped for the surface, frozen on
//! saturation of θ_d or the fin for the successive loop). They keep integrating while the
//! reference moves: the feed-forward −ż_d/u0 ignores the angle of attack, and the integral
//! supplies the rest (measured on depth-profile.toml: freezing them there doubled the depth IAE,
//! 56 → 113 m·s, the vehicle lagging 0.57 m behind the schedule). s_p is computed and logged for
//! every law. The model-based laws get the nominal reduced model Eq. (71) at the surface's u0.
class DepthChannel {
 public:
  //! Throws ParameterError naming the key of [depth] (or "vehicle.fin_limit_deg") at fault.
  DepthChannel(const DepthConfig& c, const Remus100Coefficients& nominal, double fin_limit)
      : surface_(pitch_surface(c.k1, c.k2, c.surface_u0_mps)),
        model_(nominal, c.surface_u0_mps),
        direction_(model_.g52() < 0.0 ? 1.0 : -1.0),
        law_(make_law(c.laws, {fin_limit, direction_, true}), "pitch"),
        u0_(c.surface_u0_mps),
        fin_limit_(fin_limit),
        integral_gain_(c.integral_gain),
        z_error_limit_(c.pitch_limit_deg > 0.0
                           ? deg2rad(c.pitch_limit_deg) * surface_.coefficients[1] /
                                 -surface_.coefficients[0]
                           : std::numeric_limits<double>::infinity()),
        moving_reference_(c.reference.kind != ReferenceKind::constant) {
    surface_integral_.lo = -deg2rad(c.integral_limit_deg);
    surface_integral_.hi = deg2rad(c.integral_limit_deg);
    if (law_.kind() == LawKind::attitude) {
      const SuccessiveLoopConfig* o = c.outer_loop(c.laws.controller);
      const SuccessiveLoopConfig outer = o != nullptr ? *o : SuccessiveLoopConfig{};
      DepthLoopParameters p{outer.gamma, outer.outer_integral_gain, deg2rad(outer.theta_max_deg)};
      try {
        p.validate();
      } catch (const ParameterError& e) {
        rethrow_under(e, c.laws.controller);
      }
      successive_ = p;
    }
  }

  //! The command for [t_k, t_k + Ts) from the measurement and the depth reference at t_k.
  LawOutput step(const Measurement& m, const ReferenceSample& z_ref, double Ts) noexcept {
    const double theta_ff = moving_reference_ ? -z_ref.rate / u0_ : 0.0;
    const double q_ff = moving_reference_ ? -z_ref.acceleration / u0_ : 0.0;
    // Eq. (80) with the surface's outer loop (every law: s_p is logged).
    const double z_error = z_ref.value - m.z;
    const double z_error_used = clamp(z_error, -z_error_limit_, z_error_limit_);
    const bool at_limit = integral_gain_ > 0.0 && surface_integral_.at_limit();
    const double q_loop = at_limit ? 0.0 : -integral_gain_ * z_error;
    // θ_ff is C¹ for a shaped reference; its rate q_ff jumps where z̈_d does, and fed into q̃ it
    // would kick s_p (a one-sample fin spike at every phase of a transition): q̃ takes the
    // integral's rate only, and θ̇_ff enters the nominal model alone.
    double theta_d = surface_integral_.value + theta_ff, q_d = q_loop;
    const double s =
        surface_(pitch_errors(z_ref.value, z_ref.value - z_error_used, theta_d, m.theta, q_d, m.q));
    DepthLoopCommand outer;
    if (successive_) {
      outer = pitch_command(*successive_, successive_state_, z_error);
      theta_d = outer.theta_d + theta_ff;
      q_d = 0.0;  // θ̇_d neglected, the inner loops' rate from the measurement alone
    }
    theta_d_ = theta_d;
    const auto nominal = [&]() noexcept {
      return ChannelNominal{sliding(m.theta, m.q, z_ref.rate, q_ff),
                            {model_.f5(m.theta, m.q), model_.g52()}};
    };
    const LawOutput out =
        law_.step({s, theta_d - m.theta, q_d - m.q, 0.0, NominalModel(nominal)}, Ts);
    (void)surface_integral_.add(Ts * -integral_gain_ * z_error, false);
    if (successive_)
      (void)advance(*successive_, successive_state_, outer, z_error, Ts,
                    saturation_side(out.u_unsaturated, fin_limit_), direction_);
    return out;
  }

  void columns(std::vector<std::string>& names) const {
    law_.columns(names);
    if (logs_theta_d()) names.emplace_back("theta_d");
  }
  void log(double*& row) const noexcept {
    law_.log(row);
    if (logs_theta_d()) *row++ = theta_d_;
  }
  void report(ReportSink& sink) const {
    law_.report(sink);
    sink.begin_object("outer_loop");
    if (successive_) {
      sink.text("kind", "successive");
      sink.number("gamma", successive_->gamma);
      sink.number("integral_gain", successive_->integral_gain);
      sink.number("theta_max_rad", successive_->theta_max);
      sink.number("final_integral", successive_state_.integral.value);
    } else {
      sink.text("kind", "surface");
      sink.number("integral_gain", integral_gain_);
      sink.number("integral_limit_rad", surface_integral_.hi);
      sink.number("z_error_limit_m", z_error_limit_);
      sink.number("final_theta_integral_rad", surface_integral_.value);
    }
    sink.end_object();
  }

  [[nodiscard]] const LoggedLaw& law() const noexcept { return law_; }

 private:
  [[nodiscard]] bool logs_theta_d() const noexcept {
    return successive_.has_value() || moving_reference_;
  }

  // ṡ_p ≈ drift + gain·δs on the nominal reduced model Eq. (71), Eq. (32): with s_p = c0·z̃ +
  // c1·θ̃ + q̃, z̃' = ż_d + u0·θ, θ̃' = θ̇_d − q, q̃' = q̇_d − (f5 + g52·δs). Of θ̇_d, the
  // reference's part θ̇_ff = q_ff enters; the integral option and the pitch limit are left out of
  // the model, as the design of Eq. (80) for a constant depth leaves them (measured: adding both
  // made the SMC worse on robust-disturbed, IAE 305 against 266 m·s).
  [[nodiscard]] NominalSlidingDynamics sliding(double theta, double q, double z_ref_rate,
                                               double q_ff) const noexcept {
    const auto& c = surface_.coefficients;
    return {c[0] * u0_ * theta - c[1] * q - model_.f5(theta, q) + (c[0] * z_ref_rate + c[1] * q_ff),
            -model_.g52()};
  }

  LinearSurface surface_;
  ReducedPitchModel model_;
  double direction_;  // d = sgn(∂ṡ/∂δs) = sgn(−g52) of the nominal model: +1 with Prestero's fins
  LoggedLaw law_;
  double u0_;
  double fin_limit_;
  double integral_gain_;
  double z_error_limit_;
  bool moving_reference_;
  ConditionalIntegrator surface_integral_;  // θ_loop of the surface [rad]
  std::optional<DepthLoopParameters> successive_;
  DepthLoopState successive_state_;
  double theta_d_ = 0;
};

}  // namespace afsmc::plants::remus100
