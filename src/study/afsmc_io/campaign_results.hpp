#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "afsmc_io/campaign_record.hpp"
#include "afsmc_io/envelope.hpp"

namespace afsmc::io {

//! A half-open range of run indices [begin, end).
struct RunRange {
  std::int64_t begin = 0;
  std::int64_t end = 0;
  [[nodiscard]] std::int64_t size() const noexcept { return end - begin; }
  [[nodiscard]] bool contains(std::int64_t i) const noexcept { return i >= begin && i < end; }
};

//! The envelope of many runs' depth and heading on one grid, in memory that does not grow with
//! the number of runs beyond its quantile sample: min, max and the count of runs with a value
//! are exact over every run added; the quantiles p5, p50, p95 are those of the runs with index
//! < kQuantileRuns (a sample of the campaign, fixed by the indices, so the same whatever the
//! order, thread or process that adds them).
class EnvelopeAccumulator {
 public:
  static constexpr std::int64_t kQuantileRuns = 2000;

  EnvelopeAccumulator() = default;
  EnvelopeAccumulator(std::size_t points, std::size_t columns);

  //! Run `index`'s samples, one vector per column (NaN where it has none). Thread-safe.
  void add(std::int64_t index, const std::vector<std::vector<double>>& samples);
  //! Adds another accumulator's runs (of other indices).
  void merge(const EnvelopeAccumulator& other);

  [[nodiscard]] std::size_t points() const noexcept { return points_; }
  [[nodiscard]] std::size_t columns() const noexcept { return columns_; }
  [[nodiscard]] std::int64_t runs() const noexcept { return runs_; }
  //! Column c's bands: min, max, count exact; p5, p50, p95 over the quantile sample.
  [[nodiscard]] EnvelopeBands bands(std::size_t column) const;
  //! How many runs the quantiles are drawn from (those of index < kQuantileRuns).
  [[nodiscard]] std::int64_t quantile_runs() const noexcept {
    return static_cast<std::int64_t>(sample_.size());
  }

  void encode(std::string& out) const;
  //! Reads what encode wrote at `in` (advanced past it); std::runtime_error if malformed.
  void decode(std::string_view& in);

 private:
  std::size_t points_ = 0, columns_ = 0;
  std::int64_t runs_ = 0;
  std::vector<std::vector<double>> min_, max_;    // per column, per instant
  std::vector<std::vector<std::int64_t>> count_;  // per column, per instant
  std::vector<std::pair<std::int64_t, std::vector<std::vector<double>>>> sample_;  // by index
  std::unique_ptr<std::mutex> mutex_ = std::make_unique<std::mutex>();
};

//! Everything a campaign keeps of its runs, in memory of O(1) per run: per run of its range,
//! the outcome, the acceptance, the seed, the m metrics and the k drawn values in columns
//! (8·(m + k) + 10 bytes: 130 for a two-channel plant's 14 metrics and one --vary key); the reasons
//! of the runs that failed; and the envelope of the finished runs' channel outputs, e.g. depth and
//! heading (EnvelopeAccumulator). A run's trajectory is never kept: its record is reduced to this
//! as soon as it ends.
class CampaignResults {
 public:
  CampaignResults() = default;
  //! Room for the runs of `range`, none completed; `vary_count` drawn values and the `metrics`
  //! (campaign_metrics()) per run, and the envelope of `channels` outputs on a grid of `points`
  //! instants.
  CampaignResults(RunRange range, std::size_t vary_count, std::vector<CampaignMetric> metrics,
                  std::size_t points, std::size_t channels);

  //! Stores a run's record (its index in the range; envelope samples, when it has them, go to
  //! the envelope). Thread-safe for distinct indices.
  void put(const RunRecord& record);

  [[nodiscard]] RunRange range() const noexcept { return range_; }
  [[nodiscard]] std::size_t vary_count() const noexcept { return vary_count_; }
  //! The metrics of every record, in the order of RunRecord::metrics.
  [[nodiscard]] const std::vector<CampaignMetric>& metrics() const noexcept { return metrics_; }
  //! Run `index`'s record (without envelope samples); outcome not_run if it did not run.
  [[nodiscard]] RunRecord at(std::int64_t index) const;
  [[nodiscard]] RunOutcome outcome(std::int64_t index) const noexcept {
    return static_cast<RunOutcome>(outcome_[slot(index)]);
  }
  //! `f(record)` for every completed run, in index order (one record object reused).
  void for_each(const std::function<void(const RunRecord&)>& f) const;
  //! Metric m (metrics() order) of every finished run in index order, and their
  //! indices.
  [[nodiscard]] std::vector<double> finished_metric(std::size_t m,
                                                    std::vector<std::int64_t>* indices) const;
  [[nodiscard]] const EnvelopeAccumulator& envelope() const noexcept { return envelope_; }

  //! The results of another range, adjacent or not, into these (whose range grows to cover it).
  void merge(CampaignResults&& other);

  //! As bytes, to move them between the processes of one campaign (MPI ranks of one build on one
  //! kind of machine: native byte order and IEEE doubles, copied bit for bit).
  void encode(std::string& out) const;
  //! The results encoded one after the other in `in`, merged. std::runtime_error on a
  //! truncated or malformed buffer.
  [[nodiscard]] static CampaignResults decode(std::string_view in);

 private:
  [[nodiscard]] std::size_t slot(std::int64_t index) const noexcept {
    return static_cast<std::size_t>(index - range_.begin);
  }

  //! Slot k's outcome, acceptance, seed, metrics and drawn values into `r` (not its reason).
  void fill_columns(std::size_t k, RunRecord& r) const;

  RunRange range_;
  std::size_t vary_count_ = 0;
  std::vector<CampaignMetric> metrics_;
  std::vector<std::uint8_t> outcome_, passed_;
  std::vector<std::int64_t> seed_;
  std::vector<double> values_;                                 // metrics_.size() per run
  std::vector<double> drawn_;                                  // vary_count_ per run
  std::vector<std::pair<std::int64_t, std::string>> reasons_;  // of the failed runs, by index
  std::unique_ptr<std::mutex> reasons_mutex_ = std::make_unique<std::mutex>();
  EnvelopeAccumulator envelope_;
};

}  // namespace afsmc::io
