#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "afsmc/plant_list.hpp"
#include "plants/remus100/config.hpp"

namespace afsmc::io {  // its figure hooks draw with the figures' kit (src/plot/figure_kit.hpp)
struct FigureOptions;
struct FigureScript;
struct OverlayPlan;
}  // namespace afsmc::io

namespace afsmc::plants::remus100 {

//! The REMUS 100 as a plant a scenario flies (`plant = "remus100"`): its keys are RemusConfig's.
struct Remus100Plant {
  static constexpr std::string_view name = "remus100";
  static constexpr std::string_view doc = "the REMUS 100 AUV in depth and heading (Prestero 2001)";
  using Config = RemusConfig;

  //! Depth in m, heading in degrees.
  [[nodiscard]] static ChannelReferences references(const Config& c) {
    return {{c.depth.reference, kDepthUnits}, {c.heading.reference, kHeadingUnits}};
  }
  //! The paper's Section 5 (`afsmc paper`, a hook of the paper's plant): the shipped scenarios
  //! it flies, in order (scenarios/NAME.toml).
  static constexpr std::array<std::string_view, 4> paper_cases{
      "paper-nominal", "paper-disturbed", "robust-nominal", "robust-disturbed"};
  //! Its straight-and-level trim in words (`afsmc trim`: trim_report.hpp; defined in run.cpp).
  //! An optional hook of a plant: `afsmc trim` on a plant without one says so.
  [[nodiscard]] static std::string trim(const Config& c);
  //! Its figures, optional hooks of a plant (without them the figures are those of its
  //! channels), defined in figures.cpp and compiled with the figures (afsmc::io): those of a run
  //! (depth, heading, fins, plan view, 3-D path, current, sliding variables, Vₛ, κ̂, B̂, attitude,
  //! spectra, summary: the paper's Figs. 2–11 and more) and what a comparison overlays.
  [[nodiscard]] static std::vector<io::FigureScript> run_figures(
      const std::vector<std::string>& columns, const io::FigureOptions& options);
  [[nodiscard]] static io::OverlayPlan overlay_plan(const io::FigureOptions& options);
  //! The run (assemble.hpp's make_run); defined in run.cpp, the one translation unit that
  //! compiles the REMUS's loop.
  [[nodiscard]] static std::unique_ptr<sim::Run> make_run(const Config& c,
                                                          const sim::SimulationConfig& s);
};

}  // namespace afsmc::plants::remus100
