// SIGINT/SIGTERM as a flag the long commands poll: the run, sweep, paper or render finishes
// its current files and ends as interrupted (exit 130).
#pragma once

#include <atomic>

namespace ppcbed {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>* CatchStopSignals();
// The same flag, without installing the handlers (false until a caught signal sets it).
const std::atomic<bool>* StopFlag();

}  // namespace ppcbed
