#pragma once

#include <limits>
#include <string>
#include <vector>

namespace afsmc::sim {

//! What a channel's law is and what it logs, by role: the figures and reports select a law's
//! columns by what they are, never by their names (sim::Run::law).
struct LawSummary {
  std::string controller;               //!< the law's name, e.g. "afsmc"
  std::string sliding;                  //!< the column of the sliding variable s
  std::string lyapunov;                 //!< the column of Vₛ = ½s² (Eq. (57))
  std::string switching_gain;           //!< the column of κ̂ (Eq. (56)); empty: it adapts none
  std::vector<std::string> singletons;  //!< the columns of b̂_1 … b̂_M (Eq. (54)); empty: none
  //! κ̂ at the end of the run (its state after the last step); NaN: it adapts none.
  double final_switching_gain = std::numeric_limits<double>::quiet_NaN();
  //! What the law found wrong with its run, in words (e.g. the AFSMC's afsmc_warnings); empty
  //! for a healthy run or a law that judges nothing.
  std::vector<std::string> warnings;
};

}  // namespace afsmc::sim
