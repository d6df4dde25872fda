// afsmc::make_run compiled once for the tests: it instantiates every plant's loop, which costs a
// translation unit ≈ 25 s under the sanitizers; the tests that fly a scenario call this instead.
#pragma once

#include <memory>

#include "afsmc/scenario.hpp"
#include "afsmc/sim/run.hpp"

namespace afsmc::test {

//! afsmc::make_run(s) (include/afsmc/make_run.hpp), out of line.
[[nodiscard]] std::unique_ptr<sim::Run> make_run(const Scenario& s);

}  // namespace afsmc::test
