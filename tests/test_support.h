// Shared test helpers: a fixture that fails on any MuJoCo warning, repository paths, and
// running the built `ppcbed` as a user does.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "math/compile_settings.h"
#include "math/signals.h"
#include "plant/mujoco_error.h"

namespace ppcbed::testing {

inline std::string SourcePath(const std::string& relative) { return std::string(PPCBED_SOURCE_DIR) + "/" + relative; }

// The paper's E3/E4 reference y_d = −0.4 cos(2πt) − 0.2.
inline SignalSpec PaperReference() {
  SignalSpec spec;
  spec.type = "sinusoid";
  spec.a = -0.4;
  spec.omega = 2 * M_PI;
  spec.b = -0.2;
  return spec;
}

// Removes the folders TempOut names once they have served: a test's own when that test
// passes, a suite's (named outside any test) when every test of the program has passed. A
// failed test's folders stay, and their paths are printed, for whoever looks into it.
class TempFolderJanitor final : public ::testing::EmptyTestEventListener {
 public:
  // Registers `dir` (installing the janitor as a gtest listener on the first call).
  static void Register(const std::filesystem::path& dir) {
    static TempFolderJanitor* const janitor = [] {
      auto* j = new TempFolderJanitor;  // gtest's listener list owns it
      ::testing::UnitTest::GetInstance()->listeners().Append(j);
      return j;
    }();
    const bool in_test = ::testing::UnitTest::GetInstance()->current_test_info() != nullptr;
    (in_test ? janitor->test_ : janitor->program_).push_back(dir);
  }
  void OnTestEnd(const ::testing::TestInfo& info) override { Sweep(&test_, info.result()->Passed()); }
  void OnTestProgramEnd(const ::testing::UnitTest& unit) override { Sweep(&program_, unit.Passed()); }

 private:
  static void Sweep(std::vector<std::filesystem::path>* dirs, bool passed) {
    for (const auto& dir : *dirs) {
      std::error_code ignored;  // a folder the test never created, or removed itself
      if (passed) {
        std::filesystem::remove_all(dir, ignored);
      } else if (std::filesystem::exists(dir, ignored)) {
        std::printf("kept for inspection: %s\n", dir.c_str());
      }
    }
    dirs->clear();
  }
  std::vector<std::filesystem::path> test_, program_;
};

// A fresh folder name under the temp directory, unique to this test process (the folder is
// not created); removed after the test as TempFolderJanitor says.
inline std::filesystem::path TempOut(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ppcbed_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  TempFolderJanitor::Register(dir);
  return dir;
}

inline std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct CommandResult {
  int code;
  std::string output;  // stdout and stderr
};

// Runs `command` through the shell, stdout and stderr together.
inline CommandResult RunShell(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  CommandResult r{0, ""};
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

#ifdef PPCBED_EXECUTABLE  // the ppcbed binary: not built with PPCBED_WITH_CLI=OFF
// Runs `ppcbed <args>` through the shell.
inline CommandResult RunPpcbed(const std::string& args) { return RunShell(std::string(PPCBED_EXECUTABLE) + " " + args); }

#endif  // PPCBED_EXECUTABLE

// Whether `program` is on the PATH (tests of external tools skip, saying so, without it).
inline bool OnPath(const std::string& program) { return RunShell("command -v " + program).code == 0; }

#ifdef PPCBED_EXECUTABLE
// Starts `ppcbed <args>`, waits until `started()` holds (at most 30 s, for a loaded machine),
// sends `signal` (SIGINT unless said) and returns the exit code (-1 if it did not exit normally).
inline int InterruptPpcbed(const std::vector<std::string>& args, const std::function<bool()>& started,
                           int signal = SIGINT) {
  const pid_t child = fork();
  if (child < 0) return -2;
  if (child == 0) {
    if (std::freopen("/dev/null", "w", stdout) == nullptr) _exit(126);
    std::vector<char*> argv = {const_cast<char*>(PPCBED_EXECUTABLE)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(PPCBED_EXECUTABLE, argv.data());
    _exit(127);
  }
  for (int i = 0; i < 3000 && !started(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(child, signal);
  int status = 0;
  waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
#endif  // PPCBED_EXECUTABLE

// Compiled-program settings for one test: `cache` as the cache folder, mode `mode`, the build's
// compiler unless `compiler` names one; the process's earlier settings come back afterwards.
class ScopedCompileSettings {
 public:
  explicit ScopedCompileSettings(const std::filesystem::path& cache,
                                 CompileSettings::Mode mode = CompileSettings::Mode::kWhenItPays,
                                 std::vector<std::string> compiler = {})
      : before_(CurrentCompileSettings()) {
    CompileSettings settings = CompileSettings::Defaults();
    settings.cache_folder = cache;
    settings.mode = mode;
    settings.compiler = std::move(compiler);
    SetCompileSettings(settings);
  }
  ~ScopedCompileSettings() { SetCompileSettings(before_); }
  ScopedCompileSettings(const ScopedCompileSettings&) = delete;
  ScopedCompileSettings& operator=(const ScopedCompileSettings&) = delete;

 private:
  CompileSettings before_;
};

// Any MuJoCo warning raised during a test is a failure, as in MuJoCo's own test suite.
class MujocoTest : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const auto& w : recorder_.warnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  }
  MujocoWarningRecorder recorder_;
};

}  // namespace ppcbed::testing
