#include "cli/exit_codes.h"

#include <iostream>


namespace ppcbed {

int ExitCodeFor(RunStatus status) {
  switch (status) {
    case RunStatus::kOk: return kExitOk;
    case RunStatus::kViolated: return kExitViolated;
    case RunStatus::kDiverged: return kExitDiverged;
    case RunStatus::kUnbounded: return kExitUnbounded;
    case RunStatus::kInterrupted: return kExitInterrupted;
    case RunStatus::kControllerError: return kExitInternal;
  }
  return kExitInternal;
}

int ExitCodeFor(Error::Kind kind) {
  switch (kind) {
    case Error::Kind::kInput:
    case Error::Kind::kModel:
    case Error::Kind::kRender: return kExitBadInput;
    case Error::Kind::kIo: return kExitIoFailure;
  }
  return kExitInternal;
}

int ExitCodeOf(const std::function<int()>& command) {
  try {
    return command();
  } catch (const Error& error) {
    std::cerr << "ppcbed: " << (error.kind() == Error::Kind::kRender ? "video: " : "") << error.what() << "\n";
    return ExitCodeFor(error.kind());
  } catch (const std::exception& error) {
    std::cerr << "ppcbed: internal error: " << error.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace ppcbed
