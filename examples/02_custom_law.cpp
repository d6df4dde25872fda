// Your own channel law, flown through the library's loop, outputs, compare and campaign code
// without editing the library: a super-twisting sliding mode law (Levant 1993) on the depth
// surface of Eq. (80).
//
//   u = −d·k1·|s|^½·sgn(s) + v,   dv/dt = −d·k2·sgn(s),   d = sgn(∂ṡ/∂u),
//
// a second-order sliding mode: u is continuous (the discontinuity sits in dv/dt), and s, ṡ → 0 in
// finite time for k1, k2 large enough against the bound of the disturbance's derivative. Here v
// is clamped at the actuator limit (anti-windup), and u is saturated there.
//
// The law is a value type with a Config whose keys are declared once (describe), a constructor
// from the Config and the channel's context, and step/columns/log/report (the ChannelLawType
// concept of afsmc/laws/law.hpp). One line registers it; every channel then offers
// `controller = "super_twisting"` with a [CHANNEL.super_twisting] table.
//
//   example_02_custom_law                     flies REMUS to 10 m with the law (exit 0 if it
//                                             meets the acceptance)
//   example_02_custom_law run|compare|campaign|schema|check …   the afsmc command line, with
//                                             the law, e.g.
//     example_02_custom_law compare scenarios/robust-nominal.toml
//         --controllers afsmc,super_twisting/afsmc
#include <afsmc/laws/builtin_laws.hpp>
#include <afsmc/math/angle.hpp>
#include <afsmc/math/switching.hpp>
#include <afsmc_cli/cli.hpp>
#include <afsmc_io/acceptance.hpp>
#include <afsmc_io/scenario_file.hpp>
#include <cmath>
#include <cstdio>

namespace user {

struct SuperTwistingConfig {
  double k1 = 0.3;         // [rad of fin per √(unit of s)]
  double k2 = 0.1;         // [rad of fin per s]
  double direction = 1.0;  // d = sgn(∂ṡ/∂u)

  bool operator==(const SuperTwistingConfig&) const = default;
};

void describe(afsmc::schema::Visitor& v, SuperTwistingConfig& c) {
  v.number("k1", c.k1, {"rad/sqrt(unit of s)", afsmc::schema::kPositive, "gain of |s|^(1/2)"});
  v.number("k2", c.k2, {"rad/s", afsmc::schema::kPositive, "rate of the integral term v"});
  v.number("direction", c.direction, {"", afsmc::schema::in_closed(-1, 1), "d = sgn(ds/du)"});
  v.check(c.direction == 1.0 || c.direction == -1.0, "direction", "must be 1 or -1");
}

class SuperTwistingLaw {
 public:
  using Config = SuperTwistingConfig;
  static constexpr afsmc::LawInfo info{"super_twisting", afsmc::LawKind::sliding,
                                       "super-twisting sliding mode (a user's law, example 02)"};

  SuperTwistingLaw(const Config& c, const afsmc::LawContext& context)
      : c_(c), u_max_(context.u_max) {}

  afsmc::LawOutput step(const afsmc::LawInput& in, double Ts) noexcept {
    if (!std::isfinite(in.s)) return {u_, u_};  // hold the last command
    const double d = c_.direction, sign = afsmc::sign(in.s);
    const double u = -d * c_.k1 * std::sqrt(std::abs(in.s)) * sign + v_;
    u_ = afsmc::clamp(u, -u_max_, u_max_);
    v_ = afsmc::clamp(v_ - Ts * d * c_.k2 * sign, -u_max_, u_max_);
    return {u_, u};
  }
  void columns(std::vector<std::string>& names, std::string_view suffix) const {
    names.push_back("v_" + std::string(suffix));  // logged as v_pitch in the depth channel
  }
  void log(double*& row) const noexcept { *row++ = v_; }
  void report(afsmc::ReportSink& r) const {
    r.number("k1", c_.k1);
    r.number("k2", c_.k2);
    r.number("final_v", v_);
  }

 private:
  Config c_;
  double u_max_;
  double v_ = 0;  // the integral term [rad]
  double u_ = 0;
};

}  // namespace user

int fly_the_example();

int main(int argc, char** argv) {
  try {
    afsmc::register_law<user::SuperTwistingLaw>();  // the one line
    return argc > 1 ? afsmc::cli::run_command_line(argc, argv) : fly_the_example();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

int fly_the_example() {
  // Section 5.1 of the paper (5° initial roll, z_d = 10 m, ψ_d = 30°), the depth channel with
  // the user's law and the robust presets' outer-loop options, the heading with AFSMC.
  const char* scenario = R"(
name = "02-custom-law"
[vehicle]
phi0_deg = 5.0
[depth]
controller = "super_twisting"
reference_m = 10.0
integral_gain = 0.02
pitch_limit_deg = 20.0
[depth.super_twisting]
k1 = 0.3
k2 = 0.1
[heading.afsmc]
boundary_layer = 0.05
freeze_on_saturation = true
)";
  try {
    const auto run = afsmc::io::assemble(afsmc::io::read_scenario(scenario, "02_custom_law"));
    run->run();
    const afsmc::io::Acceptance a = afsmc::io::evaluate_acceptance(*run);
    const auto& depth = a.channel("depth");
    std::printf(
        "super-twisting depth law: %s, depth held within %.1f m from %.1f s, final error %+.3f "
        "m, stern planes moving %.2f deg/s on average; acceptance %s\n",
        afsmc::sim::to_string(run->status().code), depth.tolerance, depth.held_from_s,
        depth.final_error, afsmc::rad2deg(run->metrics(0).total_variation_rate),
        a.passed() ? "passed" : "FAILED");
    return a.passed() && std::abs(depth.final_error) < 0.05 ? 0 : 1;
  } catch (const afsmc::io::ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
