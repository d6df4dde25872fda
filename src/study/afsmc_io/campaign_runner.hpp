#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "afsmc_io/campaign.hpp"
#include "afsmc_io/campaign_record.hpp"
#include "afsmc_io/campaign_results.hpp"

namespace afsmc::io {

//! The contiguous block of the N runs that process `rank` of `size` flies:
//! [⌊rank·N/size⌋, ⌊(rank+1)·N/size⌋) — blocks differ in length by at most one run.
[[nodiscard]] RunRange block_of(std::int64_t runs, int rank, int size) noexcept;

//! How a range of runs is flown.
struct RunControl {
  int threads = 1;  //!< worker threads ≥ 1 (tbb::global_control and a task_arena of that size)
  //! When it becomes true (e.g. set by a SIGINT handler), no new run starts; runs in flight
  //! finish. Runs never started keep outcome not_run. May be null.
  const std::atomic<bool>* stop = nullptr;
  std::atomic<std::int64_t>* completed = nullptr;  //!< incremented after each run; may be null
};

//! Flies runs [range.begin, range.end) of `campaign` in parallel (tbb::parallel_for, one task
//! per run, work-stealing), reducing each run's record into the results at its index as it
//! ends: the result does not depend on the thread count or the order in which runs execute, and
//! memory grows by O(1) per run (CampaignResults). Rethrows the first exception a run throws (an
//! output it cannot write).
[[nodiscard]] CampaignResults run_campaign(const Campaign& campaign, RunRange range,
                                           const RunControl& control);

}  // namespace afsmc::io
