#include "cli/stop_signal.h"

#include <csignal>

namespace ppcbed {
namespace {

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "signal handler needs a lock-free flag");

extern "C" void OnStopSignal(int) { stop_requested.store(true); }

}  // namespace

const std::atomic<bool>* CatchStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  return &stop_requested;
}

const std::atomic<bool>* StopFlag() { return &stop_requested; }

}  // namespace ppcbed
