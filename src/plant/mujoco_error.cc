#include "plant/mujoco_error.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <mutex>

namespace ppcbed {

void RecordMujocoWarning(const char* message);

namespace {

thread_local MujocoWarningRecorder* current_recorder = nullptr;

// mju_error is declared noreturn-in-spirit: MuJoCo exits if the handler returns. Throwing
// unwinds through libmujoco's frames, which Debian builds with unwind tables (tested in
// tests/src/mujoco_error_test.cc).
void ThrowOnError(const char* message) {
  throw MujocoError(std::string("MuJoCo error: ") + message);
}

void WarningHandler(const char* message) { RecordMujocoWarning(message); }

}  // namespace

void RecordMujocoWarning(const char* message) {
  if (current_recorder != nullptr) {
    current_recorder->warnings_.emplace_back(message);
  } else {
    std::fprintf(stderr, "MuJoCo warning: %s\n", message);
  }
}

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowOnError;
    mju_user_warning = WarningHandler;
  });
}

MujocoWarningRecorder::MujocoWarningRecorder() : outer_(current_recorder) {
  InstallMujocoHandlers();
  current_recorder = this;
}

MujocoWarningRecorder::~MujocoWarningRecorder() { current_recorder = outer_; }

}  // namespace ppcbed
