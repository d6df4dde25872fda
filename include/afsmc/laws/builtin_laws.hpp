#pragma once

#include <array>
#include <limits>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "afsmc/laws/afsmc_law.hpp"
#include "afsmc/laws/custom_law.hpp"
#include "afsmc/laws/fixed_law.hpp"
#include "afsmc/laws/integral_smc_law.hpp"
#include "afsmc/laws/law_registry.hpp"
#include "afsmc/laws/pid_law.hpp"
#include "afsmc/laws/smc_law.hpp"
#include "afsmc/sim/law_summary.hpp"
#include "afsmc/text/did_you_mean.hpp"
#include "afsmc/visit.hpp"

namespace afsmc {

//! A list of law types: the variant that runs them, the tuple of their scenario tables.
template <ChannelLawType... Laws>
struct LawList {
  using Variant = std::variant<Laws..., CustomLaw>;
  using Configs = std::tuple<typename Laws::Config...>;
  static constexpr std::size_t size = sizeof...(Laws);
  static constexpr std::array<std::string_view, sizeof...(Laws)> names{Laws::info.name...};
  static constexpr std::array<const LawInfo*, sizeof...(Laws)> infos{&Laws::info...};
};

//! The laws every channel offers. Adding a law to the library: its header (a Config with a
//! describe(), and the law) and one entry here.
using BuiltinLaws = LawList<AfsmcLaw, SmcLaw, PidLaw, IntegralSmcLaw, FixedLaw>;

//! Registers a law written outside the library (see LawRegistry): `afsmc::register_law<L>()`.
template <ChannelLawType L>
void register_law() {
  LawRegistry::instance().add<L>(BuiltinLaws::names);
}

//! The law a channel runs, chosen once when a run is assembled.
using ChannelLaw = BuiltinLaws::Variant;

//! Every law's table of one channel, and which one flies (`controller`).
struct ChannelLawConfig {
  std::string controller = "afsmc";
  BuiltinLaws::Configs builtin;
  std::vector<CustomLawConfig> custom = LawRegistry::instance().default_configs();

  template <class L>
  [[nodiscard]] typename L::Config& get() noexcept {
    return std::get<typename L::Config>(builtin);
  }
  template <class L>
  [[nodiscard]] const typename L::Config& get() const noexcept {
    return std::get<typename L::Config>(builtin);
  }

  bool operator==(const ChannelLawConfig&) const = default;
};

//! Every law's name: the built-in ones, then the registered ones.
[[nodiscard]] inline std::vector<LawInfo> law_infos() {
  std::vector<LawInfo> out;
  out.reserve(BuiltinLaws::size + LawRegistry::instance().entries().size());
  for (const LawInfo* i : BuiltinLaws::infos)
    out.push_back(*i);
  for (const auto& e : LawRegistry::instance().entries())
    out.push_back(*e.info);
  return out;
}

//! The law named `name`, or nullptr.
[[nodiscard]] inline const LawInfo* find_law(std::string_view name) {
  for (const LawInfo* i : BuiltinLaws::infos)
    if (i->name == name) return i;
  for (const auto& e : LawRegistry::instance().entries())
    if (e.info->name == name) return e.info;
  return nullptr;
}

//! Declares `controller` and one table per law, [NAME]; `extra(info, visitor)` may add keys to
//! a law's table first (e.g. an outer loop that only some laws use).
template <class Extra>
void describe_laws(schema::Visitor& v, ChannelLawConfig& c, std::string_view controller_doc,
                   Extra&& extra) {
  const std::vector<LawInfo> infos = law_infos();
  std::vector<schema::Choice> choices;
  std::size_t index = infos.size();
  for (std::size_t i = 0; i < infos.size(); ++i) {
    choices.push_back({infos[i].name, infos[i].doc});
    if (infos[i].name == c.controller) index = i;
  }
  if (index < infos.size()) {
    v.choice("controller", index, choices, {"", {}, controller_doc});
    c.controller = std::string(infos[index].name);
  } else {  // only a struct built in C++ can hold an unknown name
    v.check(false, "controller", "unknown controller \"" + c.controller + "\"");
  }
  std::size_t i = 0;
  std::apply(
      [&](auto&... configs) {
        (
            [&](auto& config) {
              const LawInfo& info = *BuiltinLaws::infos[i++];
              v.table(info.name, info.doc, [&](schema::Visitor& t) {
                extra(info, t);
                describe(t, config);
              });
            }(configs),
            ...);
      },
      c.builtin);
  // A registered law's table is an optional one, present when the law flies or holds a value of
  // its own: a resolved scenario is then written without the tables of laws it does not need,
  // and reads back in a program that lacks them (the CLI reads what the Python package wrote).
  for (CustomLawConfig& custom : c.custom) {
    const LawInfo& info = custom.info();
    bool present = info.name == c.controller;
    for (const auto& e : LawRegistry::instance().entries())
      if (e.info == &info) present = present || !(custom == CustomLawConfig(e.make_config()));
    v.optional_table(info.name, present, info.doc, [&, &custom = custom](schema::Visitor& t) {
      extra(info, t);
      custom.get().describe(t);
    });
  }
}

namespace detail {
template <std::size_t I = 0>
ChannelLaw make_builtin(std::size_t index, const BuiltinLaws::Configs& configs,
                        const LawContext& context) {
  if constexpr (I < BuiltinLaws::size) {
    if (I != index) return make_builtin<I + 1>(index, configs, context);
    using L = std::variant_alternative_t<I, ChannelLaw>;
    try {
      return ChannelLaw(std::in_place_index<I>, std::get<I>(configs), context);
    } catch (const ParameterError& e) {
      rethrow_under(e, L::info.name);
    }
  } else {
    throw ParameterError("controller", "no such built-in law");
  }
}
}  // namespace detail

//! Builds the law `c.controller` with its table and the channel's context. Throws ParameterError
//! naming the key at fault under the law's table ("afsmc.alpha1"), or "controller" for a name
//! that is neither built in nor registered (with a did-you-mean).
[[nodiscard]] inline ChannelLaw make_law(const ChannelLawConfig& c, const LawContext& context) {
  for (std::size_t i = 0; i < BuiltinLaws::size; ++i)
    if (BuiltinLaws::names[i] == c.controller) return detail::make_builtin(i, c.builtin, context);
  for (const CustomLawConfig& custom : c.custom) {
    if (custom.info().name != c.controller) continue;
    try {
      return ChannelLaw(std::in_place_type<CustomLaw>, custom.info(), custom.get().make(context));
    } catch (const ParameterError& e) {
      rethrow_under(e, custom.info().name);
    }
  }
  std::vector<std::string_view> names;
  for (const LawInfo& info : law_infos())
    names.push_back(info.name);
  std::string list;
  for (const std::string_view n : names)
    list += (list.empty() ? "\"" : ", \"") + std::string(n) + "\"";
  const std::string hint = did_you_mean(c.controller, names);
  throw ParameterError("controller", "\"" + c.controller + "\" is not one of " + list +
                                         (hint.empty() ? "" : "; did you mean \"" + hint + "\"?"));
}

[[nodiscard]] inline const LawInfo& info(const ChannelLaw& law) noexcept {
  return visit_noexcept(law, [](const auto& l) noexcept -> const LawInfo& {
    if constexpr (std::is_same_v<std::decay_t<decltype(l)>, CustomLaw>)
      return l.info();
    else
      return std::decay_t<decltype(l)>::info;
  });
}
inline LawOutput step(ChannelLaw& law, const LawInput& in, double Ts) noexcept {
  return visit_noexcept(law, [&](auto& l) noexcept { return l.step(in, Ts); });
}
inline void columns(const ChannelLaw& law, std::vector<std::string>& names,
                    std::string_view suffix) {
  std::visit([&](const auto& l) { l.columns(names, suffix); }, law);
}
inline void log(const ChannelLaw& law, double*& row) noexcept {
  visit_noexcept(law, [&](const auto& l) noexcept { l.log(row); });
}
inline void report(const ChannelLaw& law, ReportSink& sink) {
  std::visit([&](const auto& l) { l.report(sink); }, law);
}

//! The law's columns by role and its final state (a law with `summary(LawSummary&, suffix)`; the
//! others add nothing).
inline void summary(const ChannelLaw& law, sim::LawSummary& s, std::string_view suffix) {
  std::visit(
      [&](const auto& l) {
        if constexpr (requires { l.summary(s, suffix); }) l.summary(s, suffix);
      },
      law);
}

//! κ̂ as used at the last sample by an adaptive law (one with `kappa_used()`); NaN otherwise.
[[nodiscard]] inline double adapted_switching_gain(const ChannelLaw& law) noexcept {
  return visit_noexcept(law, [](const auto& l) noexcept {
    if constexpr (requires { l.kappa_used(); })
      return l.kappa_used();
    else
      return std::numeric_limits<double>::quiet_NaN();
  });
}

//! The band of s a sliding law treats as "on the surface": its boundary layer Φ when it has one
//! (`boundary_layer()` > 0), else its adaptation dead zone ε (`dead_zone()` > 0); {0, ""} when it
//! has neither.
struct LawBand {
  double width = 0.0;
  std::string_view source;
};
[[nodiscard]] inline LawBand sliding_band(const ChannelLaw& law) noexcept {
  return visit_noexcept(law, [](const auto& l) noexcept {
    if constexpr (requires { l.boundary_layer(); })
      if (l.boundary_layer() > 0.0) return LawBand{l.boundary_layer(), "boundary_layer"};
    if constexpr (requires { l.dead_zone(); })
      if (l.dead_zone() > 0.0) return LawBand{l.dead_zone(), "dead_zone"};
    return LawBand{};
  });
}

}  // namespace afsmc
