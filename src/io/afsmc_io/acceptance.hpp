#pragma once

#include <string>
#include <vector>

#include "afsmc/sim/run.hpp"

namespace afsmc::io {

//! One channel's verdict. Errors and tolerance in the channel's display unit (degrees for
//! angles, else its SI unit).
struct ChannelAcceptance {
  std::string name;      //!< "depth"
  std::string unit;      //!< "m", "deg"
  double tolerance = 0;  //!< allowed |r − y|
  //! From this logged time on the error stays within tolerance to the end of the last steady
  //! stretch of the reference (the end of the run for a constant one); NaN if not at its end.
  double held_from_s = 0;
  double final_error = 0;        //!< r − y at the last logged sample
  double max_settled_error = 0;  //!< max |r − y| where it is judged (finite settle_s), else NaN
  double max_abs_actuator = 0;   //!< largest actual actuator deflection [its SI unit]
  bool passed = true;            //!< held in every steady stretch, actuator within its limit
};

//! The acceptance of a run (sim::AcceptanceSpec): every channel holds its reference within
//! tolerance in every steady stretch of the reference, settle_s after it begins (+inf: by its
//! end); the plant's columns stay finite; every actuator within its limit.
struct Acceptance {
  std::vector<ChannelAcceptance> channels;
  double settle_s = 0;
  bool finite = true;  //!< no NaN or infinity in the plant's columns
  [[nodiscard]] bool passed() const noexcept;
  //! The channel named `name`; throws std::out_of_range if there is none.
  [[nodiscard]] const ChannelAcceptance& channel(std::string_view name) const;
};

[[nodiscard]] Acceptance evaluate_acceptance(const sim::Run& run);

}  // namespace afsmc::io
