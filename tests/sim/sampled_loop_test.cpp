// The sampled-data loop: its semantics on a plant with a closed-form solution (sampling, ZOH,
// substeps, logging), then on the REMUS application (determinism, divergence, the options of
// the depth outer loop, references as signals).
#include "afsmc/sim/sampled_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "afsmc/make_run.hpp"
#include "plants/remus100/assemble.hpp"
#include "remus_scenarios.hpp"

namespace {

using afsmc::ReferenceSample;
using afsmc::Scenario;
using afsmc::sim::RunStatus;

// ẋ = −a·x + b·u (+ a constant disturbance w): one channel, its actuator the held command.
class FirstOrderPlant {
 public:
  using State = Eigen::Matrix<double, 1, 1>;
  using Command = double;
  struct Inputs {
    double u, w;
  };
  using Measurement = double;
  static constexpr std::size_t channel_count = 1;

  FirstOrderPlant(double a, double b, double x0, double w = 0.0) : a_(a), b_(b), x0_(x0), w_(w) {}
  [[nodiscard]] State initial_state() const { return State(x0_); }
  Inputs actuate(const Command& u, double /*h*/) noexcept {
    u_ = u;
    ++actuations_;
    return {u, w_};
  }
  void derivative(const State& x, const Inputs& in, State& dx) const noexcept {
    dx[0] = -a_ * x[0] + b_ * in.u + in.w;
  }
  [[nodiscard]] Measurement measure(const State& x) noexcept { return x[0]; }
  [[nodiscard]] const afsmc::sim::ChannelSpec& channel(std::size_t) const { return spec_; }
  [[nodiscard]] double output(const State& x, std::size_t) const noexcept { return x[0]; }
  [[nodiscard]] double actuator(std::size_t) const noexcept { return u_; }
  [[nodiscard]] const char* divergence(const State& x) const noexcept {
    return std::abs(x[0]) > 1e6 ? "too large" : nullptr;
  }
  void columns(std::vector<std::string>& n) const {
    n.emplace_back("x");
    n.emplace_back("u");
  }
  void disturbance_columns(std::vector<std::string>& /*n*/) const {}
  void log(const State& x, const Command& u, double*& row) const noexcept {
    *row++ = x[0];
    *row++ = u;
  }
  [[nodiscard]] long actuations() const noexcept { return actuations_; }

 private:
  double a_, b_, x0_, w_;
  double u_ = 0.0;
  long actuations_ = 0;
  afsmc::sim::ChannelSpec spec_{"x", "x", "x_ref", "u", "1", false, 1e9};
};

// u = K·(r − x): a proportional autopilot.
struct Proportional {
  double K;
  double last = 0;
  double step(double /*t*/, double x, std::span<const ReferenceSample> r, double) noexcept {
    return last = K * (r[0].value - x);
  }
  void columns(std::vector<std::string>& n) const { n.emplace_back("u_p"); }
  void log(double*& row) const noexcept { *row++ = last; }
  void report(std::size_t, afsmc::ReportSink& sink) const { sink.number("K", K); }
};

afsmc::sim::LoopTiming timing(double duration, double step, double Ts, double log,
                              double delay = 0.0) {
  return afsmc::sim::LoopTiming::of({duration, step, Ts, log, 1, delay});
}

TEST(SampledLoop, ZeroOrderHoldMatchesTheExactDiscreteSolution) {
  // With the command held over [t_k, t_k + Ts): x_{k+1} = e^{−aTs}·x_k + (1 − e^{−aTs})·(b/a)·u_k,
  // u_k = K·(r − x_k). RK4 at h = Ts/4 reproduces it to its truncation error.
  const double a = 0.8, b = 2.0, K = 1.5, Ts = 0.1, r = 1.0;
  afsmc::sim::SampledLoop<FirstOrderPlant, Proportional> loop(
      FirstOrderPlant(a, b, 0.0), Proportional{K}, {afsmc::ConstantReference{r}},
      timing(5.0, Ts / 4, Ts, Ts));
  (void)loop.record();
  loop.run();
  ASSERT_EQ(loop.status().code, RunStatus::Code::finished);
  EXPECT_EQ(loop.plant().actuations(), 4 * 50);  // n = 4 plant steps per period, 50 periods
  const auto& tr = loop.trajectory();
  ASSERT_EQ(tr.names(), (std::vector<std::string>{"t", "x", "u", "x_ref", "u_p"}));
  ASSERT_EQ(tr.rows(), 51U);
  const double decay = std::exp(-a * Ts);
  double x = 0.0;
  for (std::size_t k = 0; k < tr.rows(); ++k) {
    EXPECT_NEAR(tr.column("t")[k], 0.1 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(tr.column("x")[k], x, 1e-8) << k;
    EXPECT_DOUBLE_EQ(tr.column("x_ref")[k], r);
    const double u = K * (r - tr.column("x")[k]);
    EXPECT_DOUBLE_EQ(tr.column("u")[k], u);  // the command logged at t_k is the one held after
    x = decay * x + (1.0 - decay) * (b / a) * u;
  }
}

TEST(SampledLoop, AComputationDelayAppliesEachCommandLaterInClosedForm) {
  // A delay D = d·h (h = Ts/4): over [t_k, t_k + D) the command of t_{k-1} still acts (before the
  // first: the actuator's initial 0), over [t_k + D, t_{k+1}) u_k. For D = Ts (d = 4) that is
  // x_{k+1} = e^{−aTs}·x_k + (1 − e^{−aTs})·(b/a)·u_{k−1}; for D = Ts/4 the two pieces in turn;
  // and for D = 2.5·Ts (d = 10) the command of t_{k−3} then of t_{k−2}.
  const double a = 0.8, b = 2.0, K = 1.5, Ts = 0.1, r = 1.0, h = Ts / 4;
  for (const int d : {1, 4, 10}) {
    afsmc::sim::SampledLoop<FirstOrderPlant, Proportional> loop(
        FirstOrderPlant(a, b, 0.0), Proportional{K}, {afsmc::ConstantReference{r}},
        timing(5.0, h, Ts, Ts, d * h));
    (void)loop.record();
    loop.run();
    ASSERT_EQ(loop.status().code, RunStatus::Code::finished) << d;
    const auto& tr = loop.trajectory();
    std::vector<double> u;  // the commands computed at t_0, t_1, …
    double x = 0.0;
    // x after a time τ with the command v held: e^{−aτ}·x + (1 − e^{−aτ})·(b/a)·v
    const auto hold = [&](double tau, double v) {
      x = std::exp(-a * tau) * x + (1.0 - std::exp(-a * tau)) * (b / a) * v;
    };
    for (std::size_t k = 0; k + 1 < tr.rows(); ++k) {
      EXPECT_NEAR(tr.column("x")[k], x, 1e-8) << "d = " << d << ", k = " << k;
      u.push_back(K * (r - tr.column("x")[k]));
      const auto command = [&](std::ptrdiff_t period) {
        return period < 0 ? 0.0 : u[static_cast<std::size_t>(period)];
      };
      const std::ptrdiff_t whole = d / 4;  // D = whole·Ts + rest·h
      const double rest = d % 4;
      const auto kk = static_cast<std::ptrdiff_t>(k);
      hold(rest * h, command(kk - whole - 1));
      hold(Ts - rest * h, command(kk - whole));
    }
  }
}

TEST(SampledLoop, KeepsTheActuatorsLastPeriodsAtTheControlRate) {
  // Logged every 4th period, the window still has every control period: t_k, the actuator at
  // t_k (the command of t_{k−1}, held) and the command of t_k, the last 100 periods of the run
  // (a ramp to follow: the command never settles).
  const double a = 0.8, b = 2.0, K = 1.5, Ts = 0.1, r = 1.0;
  for (const int d : {0, 4}) {
    afsmc::sim::SampledLoop<FirstOrderPlant, Proportional> loop(
        FirstOrderPlant(a, b, 0.0), Proportional{K}, {afsmc::RampReference{0.0, 0.1, 0.0}},
        timing(30.0, Ts / 4, Ts, 4 * Ts, d * Ts / 4));
    loop.run();
    ASSERT_EQ(loop.status().code, RunStatus::Code::finished);
    const afsmc::sim::ActuatorWindowResult w = loop.actuator_window(0);
    ASSERT_EQ(w.size(), afsmc::sim::ActuatorWindowResult::capacity);
    for (std::size_t i = 0; i < w.size(); ++i)
      EXPECT_NEAR(w.t[i], 30.0 - Ts * static_cast<double>(w.size() - 1 - i), 1e-9) << i;
    // Without delay the actuator is its command held; one period of delay shifts it by one more.
    EXPECT_EQ(w.follows_command(), d == 0) << d;
    if (d == 4) {
      for (std::size_t i = 2; i < w.size(); ++i)
        EXPECT_DOUBLE_EQ(w.actual[i], w.command[i - 2]) << i;
    }
  }
  // Without the spectra (a campaign's runs) nothing is kept.
  afsmc::sim::SampledLoop<FirstOrderPlant, Proportional> quiet(
      FirstOrderPlant(a, b, 0.0), Proportional{K}, {afsmc::ConstantReference{r}},
      timing(3.0, Ts, Ts, Ts));
  quiet.keep_spectra(false);
  quiet.run();
  EXPECT_EQ(quiet.actuator_window(0).size(), 0U);
}

TEST(SampledLoop, AComputationDelayIsCheckedAgainstTheTiming) {
  using afsmc::sim::LoopTiming;
  EXPECT_NO_THROW((void)LoopTiming::of({5.0, 0.01, 0.1, 0.1, 1, 1.0}));  // 10 periods
  for (const double bad : {-0.01, 0.015, 1.01, std::nan("")}) {
    try {
      (void)LoopTiming::of({5.0, 0.01, 0.1, 0.1, 1, bad});
      ADD_FAILURE() << bad;
    } catch (const afsmc::ParameterError& e) {
      EXPECT_EQ(e.parameter(), "computation_delay_s") << bad;
    }
  }
}

TEST(SampledLoop, FollowsAReferenceSignalAndMeasuresAgainstIt) {
  // A ramp reference: the log holds r(t_k), the metrics use r(t) sample by sample.
  afsmc::sim::SampledLoop<FirstOrderPlant, Proportional> loop(
      FirstOrderPlant(1.0, 1.0, 0.0), Proportional{50.0},
      {afsmc::RampReference{0.0, 0.5, 1.0, 2.0}}, timing(10.0, 0.01, 0.01, 0.01));
  (void)loop.record();
  loop.run();
  const auto& tr = loop.trajectory();
  for (std::size_t k = 0; k < tr.rows(); k += 37) {
    const double t = tr.column("t")[k];
    EXPECT_DOUBLE_EQ(tr.column("x_ref")[k],
                     afsmc::sample(afsmc::RampReference{0.0, 0.5, 1.0, 2.0}, t).value);
  }
  // The metrics hold each sample's error r(t_k) − x_k over Ts (the log period here): their IAE is
  // the logged one, far below that against the final value (2) alone.
  double iae = 0.0, iae_final = 0.0;
  for (std::size_t k = 0; k < tr.rows(); ++k) {
    iae += std::abs(tr.column("x_ref")[k] - tr.column("x")[k]) * 0.01;
    iae_final += std::abs(2.0 - tr.column("x")[k]) * 0.01;
  }
  EXPECT_NEAR(loop.metrics(0).iae, iae, 1e-12);
  EXPECT_LT(loop.metrics(0).iae, 0.2 * iae_final);
  EXPECT_NEAR(tr.column("x").back(), 2.0 * 50.0 / 51.0, 1e-6);  // the P-controller's offset
}

TEST(SampledLoop, DivergenceStopsTheRunAndKeepsTheLog) {
  afsmc::sim::SampledLoop<FirstOrderPlant, Proportional> loop(
      FirstOrderPlant(-2.0, 1.0, 1.0), Proportional{0.0}, {afsmc::ConstantReference{0.0}},
      timing(100.0, 0.01, 0.01, 0.01));
  (void)loop.record();
  loop.run();
  EXPECT_EQ(loop.status().code, RunStatus::Code::diverged);
  EXPECT_EQ(loop.status().reason, "too large");
  EXPECT_NEAR(loop.status().t, std::log(1e6) / 2.0, 0.02);
  EXPECT_GT(loop.trajectory().rows(), 100U);
  EXPECT_FALSE(loop.step());  // stays stopped
}

// u = NaN from t = 2 s on: the run stops there, and no row holds a non-finite value.
struct NanAfterTwoSeconds {
  double last = 0;
  double step(double t, double x, std::span<const ReferenceSample>, double) noexcept {
    return last = t >= 2.0 ? std::nan("") : -x;
  }
  void columns(std::vector<std::string>& n) const { n.emplace_back("u_p"); }
  void log(double*& row) const noexcept { *row++ = last; }
  void report(std::size_t, afsmc::ReportSink&) const {}
};

TEST(SampledLoop, ANonFiniteCommandEndsTheRunAtTheLastFiniteRow) {
  afsmc::sim::SampledLoop<FirstOrderPlant, NanAfterTwoSeconds> loop(
      FirstOrderPlant(1.0, 1.0, 1.0), NanAfterTwoSeconds{}, {afsmc::ConstantReference{0.0}},
      timing(10.0, 0.01, 0.01, 0.01));
  (void)loop.record();
  loop.run();
  EXPECT_EQ(loop.status().code, RunStatus::Code::diverged);
  EXPECT_EQ(loop.status().reason,
            "the " + std::string(loop.plant().channel(0).name) + " command is nan");
  EXPECT_NEAR(loop.status().t, 2.0, 1e-9);
  const auto& tr = loop.trajectory();
  ASSERT_GT(tr.rows(), 150U);
  for (std::size_t c = 0; c < tr.columns(); ++c)
    for (const double v : tr.column(c))
      EXPECT_TRUE(std::isfinite(v)) << tr.names()[c];
  EXPECT_LT(tr.column("t").back(), 2.0);
}

TEST(SampledLoop, TimingNamesTheKeyAtFault) {
  const auto key = [](afsmc::sim::SimulationConfig s) {
    try {
      (void)afsmc::sim::LoopTiming::of(s);
    } catch (const afsmc::ParameterError& e) {
      return e.parameter();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(key({200, 0.01, 0.015, 0.05, 1}), "control_period_s");
  EXPECT_EQ(key({200, 0.01, 0.01, 0.015, 1}), "log_period_s");
  EXPECT_EQ(key({200, 0.01, 0.01, 0.05, 1}), "accepted");
}

// --- REMUS as an application of the loop ------------------------------------------------------

Scenario short_disturbed() {
  return afsmc::test::disturbed(20.0);
}

bool same_trajectory(const afsmc::Trajectory& a, const afsmc::Trajectory& b) {
  if (a.names() != b.names() || a.rows() != b.rows()) return false;
  for (std::size_t c = 0; c < a.columns(); ++c)
    for (std::size_t r = 0; r < a.rows(); ++r) {
      const double x = a.at(r, c), y = b.at(r, c);
      if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
    }
  return true;
}

TEST(RemusLoop, SameScenarioAndSeedGiveIdenticalRuns) {
  auto a = afsmc::make_run(short_disturbed()), b = afsmc::make_run(short_disturbed());
  (void)a->record();
  a->run();
  (void)b->record();
  b->run();
  EXPECT_TRUE(same_trajectory(a->trajectory(), b->trajectory()));
  Scenario other = short_disturbed();
  other.simulation.seed = 2;
  auto c = afsmc::make_run(other);
  (void)c->record();
  c->run();
  EXPECT_FALSE(same_trajectory(a->trajectory(), c->trajectory()));  // the current differs
}

TEST(RemusLoop, LogsEveryLogPeriodFromZeroToTheEnd) {
  Scenario s = short_disturbed();
  s.simulation.log_period_s = 0.5;
  auto sim = afsmc::make_run(s);
  (void)sim->record();
  sim->run();
  EXPECT_EQ(sim->status().code, RunStatus::Code::finished);
  const auto t = sim->trajectory().column("t");
  ASSERT_EQ(t.size(), 41U);
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(t[i], 0.5 * static_cast<double>(i), 1e-12);
  // t, 19 plant, 2 references, per channel s, V_s, κ̂ and 6 b̂.
  EXPECT_EQ(sim->trajectory().names().size(), 1U + 19U + 2U + 2U * (3U + 6U));
  EXPECT_EQ(sim->channel(0).name, "depth");
  EXPECT_EQ(sim->channel(1).output, "psi");
}

TEST(RemusLoop, CommandIsHeldOverTheControlPeriod) {
  // Ts = 0.05 s with h = 0.01 s: five plant steps per command. A fixed fin and no lag: the actual
  // deflection equals the command at every logged sample.
  Scenario s;
  s.simulation.duration_s = 2.0;
  s.simulation.control_period_s = 0.05;
  s.simulation.log_period_s = 0.05;
  s.config_of<afsmc::plants::remus100::Remus100Plant>().depth.laws.controller = "fixed";
  s.config_of<afsmc::plants::remus100::Remus100Plant>().depth.laws.get<afsmc::FixedLaw>().command =
      3.0;
  auto sim = afsmc::make_run(s);
  (void)sim->record();
  sim->run();
  const auto ds = sim->trajectory().column("delta_s");
  const auto cmd = sim->trajectory().column("delta_s_cmd");
  for (std::size_t i = 1; i < ds.size(); ++i)
    EXPECT_DOUBLE_EQ(ds[i], cmd[i]);
  EXPECT_DOUBLE_EQ(cmd[3], afsmc::deg2rad(3.0));
  EXPECT_FALSE(sim->trajectory().has("kappa_pitch"));  // no κ̂ without AFSMC
  EXPECT_TRUE(sim->trajectory().has("kappa_yaw"));
}

TEST(RemusLoop, SubstepsConvergeToTheSameTrajectory) {
  // h = Ts and h = Ts/4 integrate the same sampled-data system: the depth after 20 s agrees to
  // RK4 accuracy (the command sequence itself is the same to first order).
  Scenario coarse;
  coarse.simulation.duration_s = 20.0;
  coarse.config_of<afsmc::plants::remus100::Remus100Plant>().depth.laws.controller = "fixed";
  coarse.config_of<afsmc::plants::remus100::Remus100Plant>().heading.laws.controller = "fixed";
  coarse.config_of<afsmc::plants::remus100::Remus100Plant>()
      .depth.laws.get<afsmc::FixedLaw>()
      .command = 2.0;
  Scenario fine = coarse;
  fine.simulation.step_s = 0.0025;
  auto a = afsmc::plants::remus100::make_loop(
      coarse.config_of<afsmc::plants::remus100::Remus100Plant>(), coarse.simulation);
  auto b = afsmc::plants::remus100::make_loop(
      fine.config_of<afsmc::plants::remus100::Remus100Plant>(), fine.simulation);
  (void)a.record();
  a.run();
  (void)b.record();
  b.run();
  EXPECT_NEAR(a.state()[afsmc::plants::remus100::StateIndex::z],
              b.state()[afsmc::plants::remus100::StateIndex::z], 1e-6);
}

TEST(RemusLoop, DivergenceStopsTheRunAndKeepsTheLog) {
  Scenario s;
  s.simulation.duration_s = 200.0;
  auto& r = s.config_of<afsmc::plants::remus100::Remus100Plant>();
  r.depth.laws.controller = "fixed";
  r.heading.laws.controller = "fixed";
  r.depth.laws.get<afsmc::FixedLaw>().command = 13.0;
  r.vehicle.coefficients = {{"Mqq", 0.0}, {"Muq", 20.0}};  // pitch damping made an amplifier
  auto sim = afsmc::make_run(s);
  (void)sim->record();
  sim->run();
  EXPECT_EQ(sim->status().code, RunStatus::Code::diverged);
  EXPECT_FALSE(sim->status().reason.empty());
  EXPECT_LT(sim->status().t, 200.0);
  EXPECT_GT(sim->trajectory().rows(), 1U);
  EXPECT_FALSE(sim->step());  // stays stopped
}

std::string rejected_key(const Scenario& s) {
  try {
    (void)afsmc::make_run(s);
  } catch (const afsmc::ParameterError& e) {
    return e.parameter();
  }
  return "accepted";
}

TEST(RemusLoop, RejectsWhatTheCoreRejectsNamingTheScenarioKey) {
  Scenario s;
  s.config_of<afsmc::plants::remus100::Remus100Plant>().depth.laws.get<afsmc::AfsmcLaw>().alpha1 =
      -1.0;
  EXPECT_EQ(rejected_key(s), "depth.afsmc.alpha1");
  Scenario t;
  t.config_of<afsmc::plants::remus100::Remus100Plant>().vehicle.coefficients = {{"Zuud", 1.0}};
  EXPECT_EQ(rejected_key(t), "vehicle.coefficients.Zuud");
  Scenario u;
  u.config_of<afsmc::plants::remus100::Remus100Plant>().depth.surface_u0_mps = 0.0;
  EXPECT_EQ(rejected_key(u), "depth.surface_u0_mps");
  Scenario v;
  v.config_of<afsmc::plants::remus100::Remus100Plant>().heading.laws.get<afsmc::PidLaw>().td_s =
      -1.0;
  v.config_of<afsmc::plants::remus100::Remus100Plant>().heading.laws.controller = "pid";
  EXPECT_EQ(rejected_key(v), "heading.pid.td_s");
  Scenario w;
  w.config_of<afsmc::plants::remus100::Remus100Plant>().vehicle.fin_rate_limit_deg_s = -1.0;
  EXPECT_EQ(rejected_key(w), "vehicle.fin_rate_limit_deg_s");
  Scenario x;
  x.config_of<afsmc::plants::remus100::Remus100Plant>().depth.laws.get<afsmc::FixedLaw>().command =
      20.0;
  x.config_of<afsmc::plants::remus100::Remus100Plant>().depth.laws.controller = "fixed";
  EXPECT_EQ(rejected_key(x), "depth.fixed.command");
  Scenario y;
  y.simulation.log_period_s = 0.015;
  EXPECT_EQ(rejected_key(y), "simulation.log_period_s");
}

TEST(RemusLoop, AnUnknownNameIsAnErrorInTheCppApiToo) {
  Scenario s;
  s.config_of<afsmc::plants::remus100::Remus100Plant>().depth.laws.controller = "afsmx";
  try {
    (void)afsmc::make_run(s);
    FAIL() << "a misspelt controller flew";
  } catch (const afsmc::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "depth.controller");
    EXPECT_NE(std::string(e.what()).find("did you mean \"afsmc\""), std::string::npos) << e.what();
  }
  Scenario t;
  t.config_of<afsmc::plants::remus100::Remus100Plant>().current.model =
      static_cast<afsmc::plants::remus100::CurrentModel>(7);  // not an enumerator
  EXPECT_EQ(rejected_key(t), "current.model");
}

TEST(RemusLoop, DepthIntegralRemovesTheSteadyError) {
  Scenario paper;
  auto& p = paper.config_of<afsmc::plants::remus100::Remus100Plant>();
  p.vehicle.phi0_deg = 5.0;
  for (auto* laws : {&p.depth.laws, &p.heading.laws}) {
    laws->get<afsmc::AfsmcLaw>().boundary_layer = 0.05;
    laws->get<afsmc::AfsmcLaw>().freeze_on_saturation = true;
  }
  Scenario integral = paper;
  integral.config_of<afsmc::plants::remus100::Remus100Plant>().depth.integral_gain = 0.02;
  auto a = afsmc::make_run(paper), b = afsmc::make_run(integral);
  (void)a->record();
  a->run();
  (void)b->record();
  b->run();
  // Eq. (80) with θ_d = 0 settles at z̃ = (1/k1 + u0/k2)·|θ_trim| (docs/design.md §5): ≈ 0.4 m.
  EXPECT_GT(a->metrics(0).steady_state_error, 0.3);
  EXPECT_LT(std::abs(b->metrics(0).steady_state_error), 0.01);
}

}  // namespace
