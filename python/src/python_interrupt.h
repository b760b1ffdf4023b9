// Ctrl-C while C++ runs without the GIL: Python's own handler cannot run until the call
// returns, so for the call's length SIGINT sets a stop flag that the library polls (the run or
// study ends as interrupted, keeping what it wrote); the package then raises KeyboardInterrupt.
// Only on the main thread, where Python receives signals; elsewhere the flag is never set.
#pragma once

#include <atomic>
#include <csignal>

namespace ppcbed::python {

class StopOnInterrupt {
 public:
  StopOnInterrupt();
  ~StopOnInterrupt();
  StopOnInterrupt(const StopOnInterrupt&) = delete;
  StopOnInterrupt& operator=(const StopOnInterrupt&) = delete;

  const std::atomic<bool>* flag() const;
  bool interrupted() const;

 private:
  bool installed_ = false;
  struct sigaction previous_ {};
};

}  // namespace ppcbed::python
