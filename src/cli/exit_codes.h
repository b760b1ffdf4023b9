// What `ppcbed`'s exit code means (docs/errors.md): 0 ok, 1 internal error, 2 bad input
// (scenario, model, flags, an input file, an output folder that holds another run), 3 the
// funnel was violated, 4 the run diverged, 5 an output could not be written (disk full,
// unwritable folder), 6 the funnel reopened without bound, 130 interrupted.
#pragma once

#include <functional>

#include "base/error.h"
#include "loop/run_metrics.h"

namespace ppcbed {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,
  kExitBadInput = 2,
  kExitViolated = 3,
  kExitDiverged = 4,
  kExitIoFailure = 5,
  kExitUnbounded = 6,
  kExitInterrupted = 130,
};

// 0 ok, 3 violated, 4 diverged, 6 unbounded, 130 interrupted.
int ExitCodeFor(RunStatus status);

// 2 for what the user gave (input, model, a video that cannot be made), 5 for a failed write.
int ExitCodeFor(Error::Kind kind);

// Runs `command`, printing an exception's message on stderr and returning its exit code.
int ExitCodeOf(const std::function<int()>& command);

}  // namespace ppcbed
