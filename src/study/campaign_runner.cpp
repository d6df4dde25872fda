#include "afsmc_io/campaign_runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace afsmc::io {

RunRange block_of(std::int64_t runs, int rank, int size) noexcept {
  if (size < 1 || rank < 0 || rank >= size || runs <= 0) return {};
  // ⌊r·N/size⌋ = r·⌊N/size⌋ + ⌊r·(N mod size)/size⌋, without overflow for any N.
  const std::int64_t quotient = runs / size, remainder = runs % size;
  const auto bound = [&](int r) { return r * quotient + r * remainder / size; };
  return {bound(rank), bound(rank + 1)};
}

CampaignResults run_campaign(const Campaign& campaign, RunRange range, const RunControl& control) {
  const std::int64_t n = std::max<std::int64_t>(0, range.size());
  CampaignResults results({range.begin, range.begin + n}, campaign.vary().size(),
                          campaign.metrics(), campaign.grid().t.size(), campaign.channels().size());
  const int threads = std::max(1, control.threads);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(threads));
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::int64_t>(0, n, 1),
        [&](const tbb::blocked_range<std::int64_t>& block) {
          for (std::int64_t k = block.begin(); k != block.end(); ++k) {
            if (control.stop != nullptr && control.stop->load(std::memory_order_relaxed)) return;
            results.put(campaign.run(range.begin + k));
            if (control.completed != nullptr)
              control.completed->fetch_add(1, std::memory_order_relaxed);
          }
        },
        tbb::simple_partitioner());
  });
  return results;
}

}  // namespace afsmc::io
