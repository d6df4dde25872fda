#pragma once

#include "afsmc/schema/schema.hpp"

namespace afsmc::schema {

//! The keys of an [acceptance] table that say where its tolerances are judged
//! (sim::AcceptanceSpec): a deadline after each transition and the final window that must hold.
inline void describe_acceptance_window(Visitor& v, double& settle_s, double& hold_s) {
  v.number("settle_s", settle_s,
           {"s", kPositiveOrInf,
            "within this long after each transition of the reference ends, the error must be "
            "within tolerance and stay so until the next transition (inf: no deadline)"});
  v.number("hold_s", hold_s,
           {"s", kNonNegative,
            "the error must stay within tolerance over the last hold_s of every steady stretch "
            "of the reference (the run's end for the last; the whole stretch if shorter); 0 "
            "with settle_s = inf: at the last sample only"});
}

}  // namespace afsmc::schema
