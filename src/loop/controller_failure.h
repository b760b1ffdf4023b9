// What a controller throws from Evaluate when it cannot give a command at all — a controller
// written in another language whose code raised. The sampled loop ends the run there with
// status controller_error and this message as its reason, so the trace and metrics so far are
// kept; any other exception from a controller is a bug and passes through.
#pragma once

#include <stdexcept>
#include <string>

namespace ppcbed {

class ControllerFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ppcbed
