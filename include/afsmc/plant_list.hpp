#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "afsmc/reference/reference_config.hpp"
#include "afsmc/schema/schema.hpp"
#include "afsmc/sim/simulation_config.hpp"

namespace afsmc {

namespace sim {
class Run;
}

//! The references of a plant's channels, in the order of its run's channels, each with the units
//! its keys are in (the figures and reports say them in words).
using ChannelReferences = std::vector<std::pair<ReferenceConfig, ReferenceUnits>>;

//! What a plant declares to be flown from a scenario file, as a law declares itself to the
//! LawList: its `plant = "NAME"`, a line of doc, the Config of its part of a scenario (its keys
//! by describe(), found by ADL), its channels' references, and make_run (defined in the one
//! translation unit of the plant that instantiates its loop, plants/NAME/run.cpp; a reader of
//! scenarios never pays for a loop).
template <class P>
concept PlantDescription = std::default_initializable<typename P::Config> &&
    std::equality_comparable<typename P::Config> &&
    requires(typename P::Config& config, const typename P::Config& c, schema::Visitor& v,
             const sim::SimulationConfig& s) {
  { P::name } -> std::convertible_to<std::string_view>;
  { P::doc } -> std::convertible_to<std::string_view>;
  describe(v, config);
  { P::references(c) } -> std::same_as<ChannelReferences>;
  { P::make_run(c, s) } -> std::same_as<std::unique_ptr<sim::Run>>;
};

//! The plants a scenario can fly, in the order of `plant`'s choices (the first is the default):
//! the scenario's variant of configurations, the choices and their docs follow from it, so that
//! one line adds a plant.
template <PlantDescription... P>
struct PlantList {
  static constexpr std::size_t size = sizeof...(P);
  //! The plant's part of a scenario: one alternative per plant, in the list's order.
  using Config = std::variant<typename P::Config...>;
  template <std::size_t I>
  using At = std::tuple_element_t<I, std::tuple<P...>>;
  //! The position of plant Q in the list.
  template <class Q>
  static constexpr std::size_t index_of = [] {
    std::size_t i = 0;
    (void)((std::is_same_v<Q, P> ? false : (++i, true)) && ...);
    return i;
  }();
  static constexpr std::array<schema::Choice, size> choices{{{P::name, P::doc}...}};

  //! f(descriptor{}) for the plant at `index` (< size).
  template <class F>
  static auto visit(std::size_t index, F&& f) {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      using R = decltype(f(At<0>{}));
      if constexpr (std::is_void_v<R>) {
        (void)((index == I ? (f(At<I>{}), true) : false) || ...);
      } else {
        std::optional<R> r;
        (void)((index == I ? (r.emplace(f(At<I>{})), true) : false) || ...);
        return std::move(*r);
      }
    }
    (std::index_sequence_for<P...>{});
  }

  static_assert(size > 0, "a plant list names at least one plant");
  static_assert(
      [] {
        for (std::size_t i = 0; i < size; ++i)
          for (std::size_t j = i + 1; j < size; ++j)
            if (choices[i].name == choices[j].name) return false;
        return true;
      }(),
      "every plant of a list has its own name");
  template <class C>
  static constexpr std::size_t plants_with_config =
      (std::size_t{std::is_same_v<C, typename P::Config>} + ...);
  static_assert(
      ((plants_with_config<typename P::Config> == 1) && ...),
      "every plant of a list has its own Config (the scenario's variant tells them apart)");
};

}  // namespace afsmc
