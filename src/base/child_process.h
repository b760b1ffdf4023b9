// Runs an external program (the C compiler of the program cache) with a deadline and a stop
// flag: a program that never returns, or a SIGINT/SIGTERM to ppcbed while it runs, kills it
// instead of hanging the caller.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace ppcbed {

struct ChildLimits {
  double timeout_seconds = 60;                   // killed (SIGKILL) after this long
  const std::atomic<bool>* stop = nullptr;       // killed when this becomes true
  const std::atomic<bool>* cancel = nullptr;     // likewise: the caller's own shutdown
};

struct ChildOutcome {
  bool ok = false;       // it ran and exited 0
  std::string problem;   // why not: cannot start, exit status, signal, timeout, stopped
  std::string output;    // its stdout and stderr, the first 400 bytes
};

// Runs argv[0] (looked up on PATH) with stdout and stderr into `log`, which is removed after.
ChildOutcome RunChild(const std::vector<std::string>& argv, const std::filesystem::path& log,
                      const ChildLimits& limits);

}  // namespace ppcbed
