#pragma once

#include <span>
#include <string>

namespace afsmc::sim {

//! Where a run's logged rows go as they are made: a file writer, an in-memory table, a monitor
//! that judges the run on the fly. The loop calls `header` once, when the sink is attached (the
//! names in row order; the span is valid during the call only), then `row` for every logged
//! sample, in time order, every value finite. `row` is on the hot path: it allocates
//! nothing and throws nothing (a sink that fails, e.g. a full disk, remembers it and says so when
//! asked after the run).
class RowSink {
 public:
  RowSink() = default;
  RowSink(const RowSink&) = default;
  RowSink& operator=(const RowSink&) = default;
  RowSink(RowSink&&) = default;
  RowSink& operator=(RowSink&&) = default;
  virtual ~RowSink() = default;

  virtual void header(std::span<const std::string> names) = 0;
  virtual void row(std::span<const double> values) noexcept = 0;
};

}  // namespace afsmc::sim
