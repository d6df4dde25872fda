#pragma once

#include <string>

namespace afsmc::sim {

//! One channel of a plant, as the loop measures it: an output reached by one actuator, tracked
//! against one reference.
struct ChannelSpec {
  std::string name;                   //!< e.g. "depth"
  std::string output;                 //!< trajectory column of the true output, e.g. "z"
  std::string reference;              //!< trajectory column of its reference, e.g. "z_ref"
  std::string actuator;               //!< trajectory column of the actual actuator, e.g. "delta_s"
  std::string unit;                   //!< SI unit of the output: "m", "rad"
  bool angle = false;                 //!< errors through the smallest signed angle
  double actuator_limit = 0;          //!< amplitude limit of the actuator (+inf: none)
  std::string actuator_unit = "rad";  //!< SI unit of the actuator: "rad" (a fin), "N", "N·m"
};

}  // namespace afsmc::sim
