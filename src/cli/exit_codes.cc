#include "exit_codes.h"

#include <iostream>

#include "input_error.h"
#include "io_error.h"
#include "mujoco_error.h"
#include "render_error.h"

namespace ppcbed {

int ExitCodeFor(RunStatus status) {
  switch (status) {
    case RunStatus::kOk: return kExitOk;
    case RunStatus::kViolated: return kExitViolated;
    case RunStatus::kDiverged: return kExitDiverged;
    case RunStatus::kUnbounded: return kExitUnbounded;
    case RunStatus::kInterrupted: return kExitInterrupted;
  }
  return kExitInternal;
}

int ExitCodeOf(const std::function<int()>& command) {
  try {
    return command();
  } catch (const InputError& error) {  // ConfigError too
    std::cerr << "ppcbed: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const MujocoError& error) {
    std::cerr << "ppcbed: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const RenderError& error) {
    std::cerr << "ppcbed: video: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const IoError& error) {
    std::cerr << "ppcbed: " << error.what() << "\n";
    return kExitIoFailure;
  } catch (const std::exception& error) {
    std::cerr << "ppcbed: internal error: " << error.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace ppcbed
