#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace afsmc::plants::remus100 {

//! The REMUS's two channels, in the order of its run's (Vehicle::depth, Vehicle::heading), each
//! named as its scenario table ([depth], [heading]): the name is written once, here.
inline constexpr std::size_t kDepthChannel = 0, kHeadingChannel = 1;
inline constexpr std::array<std::string_view, 2> kChannelNames{"depth", "heading"};

}  // namespace afsmc::plants::remus100
