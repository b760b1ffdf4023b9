// Routes MuJoCo's error and warning callbacks away from its defaults. MuJoCo's default
// error handler appends to MUJOCO_LOG.TXT, waits for Enter and exits; a tool and its tests
// must never do that. Errors become C++ exceptions; warnings are recorded per thread so a
// run (or a test) can report or reject them.
#pragma once

#include <string>
#include <vector>

#include "base/error.h"

namespace ppcbed {

// Thrown for a MuJoCo error (mju_error) and for model loading/compilation failures.
class MujocoError : public Error {
 public:
  explicit MujocoError(const std::string& what) : Error(Kind::kModel, what) {}
};

// Installs ppcbed's handlers into mju_user_error / mju_user_warning. Idempotent and
// thread-safe; every entry point that touches MuJoCo calls it.
void InstallMujocoHandlers();

// Collects the warnings MuJoCo raises on this thread while the recorder is alive.
// Recorders nest: the innermost one receives the warnings.
class MujocoWarningRecorder {
 public:
  MujocoWarningRecorder();
  ~MujocoWarningRecorder();
  MujocoWarningRecorder(const MujocoWarningRecorder&) = delete;
  MujocoWarningRecorder& operator=(const MujocoWarningRecorder&) = delete;

  const std::vector<std::string>& warnings() const { return warnings_; }
  void Clear() { warnings_.clear(); }

 private:
  friend void RecordMujocoWarning(const char* message);
  std::vector<std::string> warnings_;
  MujocoWarningRecorder* outer_;
};

}  // namespace ppcbed
