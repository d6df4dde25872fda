#include "test_runs.hpp"

#include "afsmc/make_run.hpp"

namespace afsmc::test {

std::unique_ptr<sim::Run> make_run(const Scenario& s) {
  return afsmc::make_run(s);
}

}  // namespace afsmc::test
