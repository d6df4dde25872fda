#pragma once

#include <string>

namespace afsmc::sim {

//! How a run ended.
struct RunStatus {
  enum class Code { running, finished, diverged };
  Code code = Code::running;
  double t = 0;        //!< time of the last completed control step [s]
  std::string reason;  //!< why it diverged
};

[[nodiscard]] inline const char* to_string(RunStatus::Code c) noexcept {
  switch (c) {
    case RunStatus::Code::running:
      return "running";
    case RunStatus::Code::finished:
      return "finished";
    case RunStatus::Code::diverged:
      return "diverged";
  }
  return "?";
}

}  // namespace afsmc::sim
