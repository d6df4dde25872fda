#pragma once

#include <array>
#include <atomic>
#include <csignal>
#include <stdexcept>

namespace afsmc::app {

//! Set by the SIGINT/SIGTERM handler of StopSignalGuard: lock-free, hence async-signal-safe.
std::atomic<bool>& stop_requested() noexcept;

//! Thrown out of a run's progress callback once a stop was requested: the flight ends there, and
//! the command's output folder is removed unpublished as the exception unwinds.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted (SIGINT or SIGTERM): nothing was published") {}
};

//! Catches SIGINT and SIGTERM for its lifetime (mpirun turns a Ctrl-C into SIGTERM for its
//! ranks): they set stop_requested(). SA_RESETHAND: a second signal kills as usual. Install it
//! before the staging folder exists, so that an interrupt never leaves one.
class StopSignalGuard {
 public:
  StopSignalGuard();
  ~StopSignalGuard();
  StopSignalGuard(const StopSignalGuard&) = delete;
  StopSignalGuard& operator=(const StopSignalGuard&) = delete;

 private:
  static constexpr std::array<int, 2> kSignals{SIGINT, SIGTERM};
  std::array<struct sigaction, 2> previous_{};
  std::array<bool, 2> installed_{};
};

}  // namespace afsmc::app
