#pragma once

#include <array>
#include <string>
#include <vector>

#include "afsmc/control/afsmc_channel.hpp"
#include "afsmc/control/afsmc_diagnostics.hpp"
#include "afsmc/laws/law.hpp"
#include "afsmc/sim/law_summary.hpp"

namespace afsmc {

inline constexpr std::array kSDeltaAdaptationValues{SDeltaAdaptation::none, SDeltaAdaptation::kappa,
                                                    SDeltaAdaptation::all};
inline constexpr std::array<schema::Choice, 3> kSDeltaAdaptationChoices{{
    {"none", "B and kappa adapt on s (the paper)"},
    {"kappa", "kappa on s_delta (no wind-up inside the layer), B on s (learns steady offsets)"},
    {"all", "B and kappa on s_delta (Slotine & Li)"},
}};
inline constexpr schema::Choices<SDeltaAdaptation> kSDeltaAdaptations{kSDeltaAdaptationValues,
                                                                      kSDeltaAdaptationChoices};

//! [CHANNEL.afsmc]: the adaptive fuzzy sliding mode law of Eqs. (40)–(56) as a scenario states
//! it. Defaults: the paper's Section 5.1 (depth: α1 = 10, α2 = 8; a channel may change them).
struct AfsmcConfig : AfsmcGains {
  int rules = 6;
  double s_max = 1.0;
  std::vector<double> centres, widths;
  std::vector<double> b0 = {-0.5, -0.25, -0.05, 0.05, 0.25, 0.5};

  bool operator==(const AfsmcConfig&) const = default;
};

inline void describe(schema::Visitor& v, AfsmcConfig& a) {
  using schema::Key;
  schema::integer(v, "rules", a.rules, 1, kMaxRules,
                  {"", {}, "rule count n_r (the paper: 6 singletons)"});
  v.number("s_max", a.s_max,
           {"unit of s", schema::kPositive,
            "Gaussian centres evenly over [-s_max, s_max], widths = their spacing (Eq. (40))"});
  v.numbers(
      "centres", a.centres,
      {"unit of s", schema::kAnyFinite, "explicit centres c_r (with widths; override s_max)"});
  v.numbers("widths", a.widths,
            {"unit of s", schema::kPositive, "explicit widths sigma_r, one per centre"});
  v.numbers("b0", a.b0, {"unit of u", schema::kAnyFinite, "initial singletons B(0), one per rule"});
  v.number("alpha1", a.alpha1, {"1/s", schema::kPositive, "singleton adaptation rate, Eq. (54)"});
  v.number("alpha2", a.alpha2,
           {"1/s", schema::kPositive, "switching-gain adaptation rate, Eq. (56)"});
  v.number("kappa0", a.kappa0, {"unit of u", schema::kNonNegative, "initial switching gain"});
  v.number("direction", a.direction,
           {"", schema::in_closed(-1, 1), "control direction d = sgn(ds/du): 1 or -1"});
  v.number("boundary_layer", a.boundary_layer,
           {"unit of s", schema::kNonNegative, "Phi: sat(s/Phi) replaces sgn(s); 0 = sgn (paper)"});
  v.number("dead_zone", a.dead_zone,
           {"unit of s", schema::kNonNegative, "epsilon: no adaptation while |s| < epsilon"});
  v.number("b_min", a.b_min, {"unit of u", schema::kExtended, "projection: lower bound of B"});
  v.number("b_max", a.b_max, {"unit of u", schema::kExtended, "projection: upper bound of B"});
  v.number("kappa_max", a.kappa_max,
           {"unit of u", schema::kExtended, "projection: upper bound of kappa"});
  v.number("leakage", a.leakage,
           {"1/s", schema::kNonNegative, "sigma-modification towards B(0) and kappa0"});
  v.number("leakage_bound", a.leakage_bound,
           {"unit of u", schema::kNonNegative,
            "M0 of the switching sigma-modification: no leakage within M0 of the initial "
            "values, full sigma beyond 2*M0; 0 = fixed sigma"});
  v.boolean("freeze_on_saturation", a.freeze_on_saturation,
            {"", {}, "no adaptation that pushes the command further into saturation"});
  schema::choice(v, "adapt_on_s_delta", a.adapt_on_s_delta, kSDeltaAdaptations,
                 {"",
                  {},
                  "which estimates adapt on s_delta = s - Phi*sat(s/Phi) (nothing inside "
                  "the boundary layer) rather than on s"});
  v.boolean("continuous_dead_zone", a.continuous_dead_zone,
            {"", {}, "adapt on s - epsilon*sat(s/epsilon) instead of the hard dead zone"});
  v.check(a.adapt_on_s_delta == SDeltaAdaptation::none || a.boundary_layer > 0.0,
          "adapt_on_s_delta", "needs a boundary layer (boundary_layer > 0)");
  const auto n = static_cast<std::size_t>(a.rules);
  v.check(a.direction == 1.0 || a.direction == -1.0, "direction",
          "the control direction sgn(ds/du) must be 1 or -1");
  v.check(a.b0.size() == n, "b0",
          "needs one initial singleton per rule (" + std::to_string(a.b0.size()) +
              " for rules = " + std::to_string(n) + ")");
  v.check(a.centres.size() == a.widths.size() && (a.centres.empty() || a.centres.size() == n),
          a.centres.empty() ? "widths" : "centres",
          "centres and widths go together, one each per rule (rules = " + std::to_string(n) + ")");
  v.check(!(a.b_min > a.b_max), "b_min", "must be <= b_max");
  v.check(!(a.kappa_max < a.kappa0), "kappa_max", "must be >= kappa0");
  for (std::size_t r = 0; r < a.b0.size(); ++r)
    v.check(a.b0[r] >= a.b_min && a.b0[r] <= a.b_max, "b0",
            "b0[" + std::to_string(r) + "] lies outside [b_min, b_max]");
}

//! AFSMC on the channel's sliding variable (Eqs. (49), (54)–(56); control/afsmc_channel.hpp).
//! Logs κ̂ (kappa_SUFFIX) and the singletons B̂ (b_SUFFIX_0 …) as the sample's command used them,
//! before they adapted: a row's u = B̂ᵀw(s) − κ̂·sgn(s) (Eq. (49)) holds with its own values.
class AfsmcLaw {
 public:
  using Config = AfsmcConfig;
  static constexpr LawInfo info{"afsmc", LawKind::sliding,
                                "adaptive fuzzy sliding mode control, Eqs. (40)-(56)"};

  AfsmcLaw(const Config& c, const LawContext& context) {
    params_.partition = c.centres.empty() ? GaussianPartition::evenly_spaced(c.rules, c.s_max)
                                          : GaussianPartition{rules(c.centres, "centres"),
                                                              rules(c.widths, "widths")};
    static_cast<AfsmcGains&>(params_) = c;  // the gains as stated, declared once (AfsmcGains)
    params_.b0 = rules(c.b0, "b0");
    params_.u_max = context.u_max;
    renamed("", {{"partition.centres", "centres"}, {"partition.widths", "widths"}},
            [&] { params_.validate(); });
    state_ = initial_state(params_);
    kappa_used_ = state_.kappa_hat;
    b_used_ = state_.b_hat;
  }

  LawOutput step(const LawInput& in, double Ts) noexcept {
    kappa_used_ = state_.kappa_hat;
    b_used_ = state_.b_hat;
    const AfsmcOutput out = afsmc::step(params_, state_, in.s, Ts);
    diagnostics_.update(params_, kappa_used_, state_, out, in.s);
    return {out.u, out.u_unsaturated};
  }

  void columns(std::vector<std::string>& names, std::string_view suffix) const {
    names.push_back(kappa_column(suffix));
    for (int i = 0; i < params_.rules(); ++i)
      names.push_back(singleton_column(suffix, i));
  }
  //! Its columns by role (κ̂, the singletons) and κ̂ at the end.
  void summary(sim::LawSummary& s, std::string_view suffix) const {
    s.switching_gain = kappa_column(suffix);
    for (int i = 0; i < params_.rules(); ++i)
      s.singletons.push_back(singleton_column(suffix, i));
    s.final_switching_gain = state_.kappa_hat;
    s.warnings = afsmc_warnings(diagnostics());
  }
  void log(double*& row) const noexcept {
    *row++ = kappa_used_;
    for (Eigen::Index i = 0; i < b_used_.size(); ++i)
      *row++ = b_used_[i];
  }
  void report(ReportSink& r) const {
    r.integer("rules", params_.rules());
    r.number("alpha1", params_.alpha1);
    r.number("alpha2", params_.alpha2);
    r.begin_object("robust");
    r.number("boundary_layer", params_.boundary_layer);
    r.number("dead_zone", params_.dead_zone);
    r.number("b_min", params_.b_min);
    r.number("b_max", params_.b_max);
    r.number("kappa_max", params_.kappa_max);
    r.number("leakage", params_.leakage);
    r.number("leakage_bound", params_.leakage_bound);
    r.boolean("freeze_on_saturation", params_.freeze_on_saturation);
    r.text("adapt_on_s_delta", kSDeltaAdaptations.name(params_.adapt_on_s_delta));
    r.boolean("continuous_dead_zone", params_.continuous_dead_zone);
    r.end_object();
    r.number("final_kappa", state_.kappa_hat);
    r.numbers("final_b", {state_.b_hat.data(), static_cast<std::size_t>(state_.b_hat.size())});
    const AfsmcDiagnosticsResult d = diagnostics();
    r.begin_object("diagnostics");
    r.number("slope_start", d.slope_start);
    r.number("slope_end", d.slope_end);
    r.number("b_distance", d.b_distance);
    r.number("b_at_bound_fraction", d.b_at_bound_fraction);
    r.number("kappa_at_max_fraction", d.kappa_at_max_fraction);
    r.number("kappa_held_fraction", d.kappa_held_fraction);
    r.number("switching_share", d.switching_share);
    r.number("jump_fraction", d.jump_fraction);
    r.end_object();
  }
  //! What the run did with the estimates (afsmc_diagnostics.hpp).
  [[nodiscard]] AfsmcDiagnosticsResult diagnostics() const noexcept {
    return diagnostics_.result(params_, state_);
  }

  [[nodiscard]] const AfsmcParameters& parameters() const noexcept { return params_; }
  [[nodiscard]] double kappa_used() const noexcept { return kappa_used_; }
  [[nodiscard]] double boundary_layer() const noexcept { return params_.boundary_layer; }
  [[nodiscard]] double dead_zone() const noexcept { return params_.dead_zone; }
  [[nodiscard]] const AfsmcState& state() const noexcept { return state_; }

 private:
  static std::string kappa_column(std::string_view suffix) {
    return "kappa_" + std::string(suffix);
  }
  static std::string singleton_column(std::string_view suffix, int i) {
    return "b_" + std::string(suffix) + "_" + std::to_string(i);
  }
  static RuleVector rules(const std::vector<double>& v, const char* name) {
    require(v.size() <= static_cast<std::size_t>(kMaxRules), name,
            "at most " + std::to_string(kMaxRules) + " rules");
    RuleVector r(static_cast<Eigen::Index>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i)
      r[static_cast<Eigen::Index>(i)] = v[i];
    return r;
  }

  AfsmcParameters params_;
  AfsmcState state_;
  double kappa_used_;  // κ̂ of the last sample, before it adapted
  RuleVector b_used_;  // B̂ of the last sample, before it adapted
  AfsmcDiagnostics diagnostics_;
};

}  // namespace afsmc
