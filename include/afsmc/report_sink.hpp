#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace afsmc {

//! Where a law reports its parameters and final state (metrics.json): nested objects of named
//! values. Implemented by the writers (io); not a hot path.
class ReportSink {
 public:
  ReportSink() = default;
  ReportSink(const ReportSink&) = delete;
  ReportSink& operator=(const ReportSink&) = delete;
  virtual ~ReportSink() = default;
  virtual void number(std::string_view key, double value) = 0;
  virtual void integer(std::string_view key, std::int64_t value) = 0;
  virtual void boolean(std::string_view key, bool value) = 0;
  virtual void text(std::string_view key, std::string_view value) = 0;
  virtual void numbers(std::string_view key, std::span<const double> values) = 0;
  virtual void begin_object(std::string_view key) = 0;
  virtual void end_object() = 0;
};

}  // namespace afsmc
