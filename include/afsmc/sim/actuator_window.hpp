#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace afsmc::sim {

//! An actuator's last stretch of a run at the control rate (the result of ActuatorWindow):
//! samples i < size() at t[i], the actual actuator at t[i] and the command computed at t[i]
//! (held over [t[i], t[i] + Ts) once it reaches the actuator).
struct ActuatorWindowResult {
  static constexpr std::size_t periods = 100;  //!< the window's length [control periods]
  static constexpr std::size_t capacity = periods + 1;

  std::array<double, capacity> t{};        //!< sample times [s]
  std::array<double, capacity> actual{};   //!< the actuator at t[i]
  std::array<double, capacity> command{};  //!< the command computed at t[i]
  std::size_t count = 0;                   //!< samples in the window (periods + 1 in a long run)

  [[nodiscard]] std::size_t size() const noexcept { return count; }
  //! Σ |actual[i] − actual[i−1]| over the window.
  [[nodiscard]] double variation() const noexcept {
    double sum = 0.0;
    for (std::size_t i = 1; i < count; ++i)
      sum += std::abs(actual[i] - actual[i - 1]);
    return sum;
  }
  //! Whether the actuator is at each sample exactly where the previous command put it
  //! (actual[i + 1] == command[i]): an ideal actuator without delay, whose trajectory is the
  //! command held over each period. False for a window of fewer than two samples.
  [[nodiscard]] bool follows_command() const noexcept {
    if (count < 2) return false;
    for (std::size_t i = 0; i + 1 < count; ++i)
      if (actual[i + 1] != command[i]) return false;
    return true;
  }
};

//! Keeps, of a run sampled once per control period, the last ActuatorWindowResult::periods
//! periods of the actual actuator and its command: the steady state the zoom of an actuator
//! figure shows at the control rate (a log slower than the control rate aliases a chattering
//! actuator: 32 Hz logged at 20 Hz looks like 8 Hz). A ring of periods + 1 samples: fixed memory
//! (≈ 2.4 KB), update() allocates nothing. A non-finite sample ends the record (the samples
//! before it stay).
class ActuatorWindow {
 public:
  static constexpr std::size_t capacity = ActuatorWindowResult::capacity;

  //! Records the sample of t: the actual actuator and the command computed at t.
  void update(double t, double actual, double command) noexcept {
    if (stopped_) return;
    if (!std::isfinite(t) || !std::isfinite(actual) || !std::isfinite(command)) {
      stopped_ = true;
      return;
    }
    const auto i = static_cast<std::size_t>(n_ % capacity);
    t_[i] = t;
    actual_[i] = actual;
    command_[i] = command;
    ++n_;
  }

  //! The last samples recorded, oldest first.
  [[nodiscard]] ActuatorWindowResult result() const noexcept {
    ActuatorWindowResult w;
    const std::uint64_t first = n_ > capacity ? n_ - capacity : 0;
    for (std::uint64_t n = first; n < n_; ++n) {
      const auto i = static_cast<std::size_t>(n % capacity);
      w.t[w.count] = t_[i];
      w.actual[w.count] = actual_[i];
      w.command[w.count] = command_[i];
      ++w.count;
    }
    return w;
  }

 private:
  std::array<double, capacity> t_{};
  std::array<double, capacity> actual_{};
  std::array<double, capacity> command_{};
  std::uint64_t n_ = 0;
  bool stopped_ = false;
};

}  // namespace afsmc::sim
