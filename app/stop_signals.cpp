#include "stop_signals.hpp"

namespace afsmc::app {

namespace {
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_stop_signal(int) {
  g_stop.store(true, std::memory_order_relaxed);
}
}  // namespace

std::atomic<bool>& stop_requested() noexcept {
  return g_stop;
}

StopSignalGuard::StopSignalGuard() {
  g_stop.store(false);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  for (std::size_t i = 0; i < kSignals.size(); ++i)
    installed_[i] = ::sigaction(kSignals[i], &action, &previous_[i]) == 0;
}

StopSignalGuard::~StopSignalGuard() {
  for (std::size_t i = 0; i < kSignals.size(); ++i)
    if (installed_[i]) ::sigaction(kSignals[i], &previous_[i], nullptr);
}

}  // namespace afsmc::app
