#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "afsmc/plant_list.hpp"
#include "plants/remus100/config.hpp"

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
  //! Its straight-and-level trim in words (`afsmc trim`: trim_report.hpp; defined in run.cpp).
  //! An optional hook of a plant: `afsmc trim` on a plant without one says so.
  [[nodiscard]] static std::string trim(const Config& c);
  //! The run (assemble.hpp's make_run); defined in run.cpp, the one translation unit that
  //! compiles the REMUS's loop.
  [[nodiscard]] static std::unique_ptr<sim::Run> make_run(const Config& c,
                                                          const sim::SimulationConfig& s);
};

}  // namespace afsmc::plants::remus100
