#include "base/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

#include "base/number_format.h"

extern char** environ;

namespace ppcbed {
namespace {

bool Set(const std::atomic<bool>* flag) { return flag != nullptr && flag->load(); }

std::string FirstBytes(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string first(400, '\0');
  in.read(first.data(), static_cast<std::streamsize>(first.size()));
  first.resize(static_cast<size_t>(in.gcount()));
  return first;
}

// Waits for `pid` to exit, killing it at the deadline or on a stop; the problem or "".
std::string Reap(pid_t pid, const ChildLimits& limits, int* status) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(limits.timeout_seconds);
  std::string problem;
  for (auto pause = std::chrono::microseconds(200);;) {
    const pid_t done = waitpid(pid, status, WNOHANG);
    if (done == pid) return problem;
    if (done < 0 && errno != EINTR) return "cannot wait for it: " + std::string(std::strerror(errno));
    if (problem.empty()) {
      if (Set(limits.stop) || Set(limits.cancel)) problem = "stopped (ppcbed was asked to stop)";
      if (Clock::now() > deadline) problem = "gave no answer within " + FormatDouble(limits.timeout_seconds) + " s";
      if (!problem.empty()) kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(pause);  // a compiler takes 0.05-2 s: 200 µs to 10 ms polls
    pause = std::min(pause * 2, std::chrono::microseconds(10'000));
  }
}

}  // namespace

ChildOutcome RunChild(const std::vector<std::string>& args, const std::filesystem::path& log,
                      const ChildLimits& limits) {
  ChildOutcome outcome;
  std::vector<std::string> words = args;
  std::vector<char*> argv;
  for (std::string& a : words) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    outcome.problem = "cannot run " + args[0] + ": " + std::strerror(spawned);
    return outcome;
  }
  int status = 0;
  outcome.problem = Reap(pid, limits, &status);
  outcome.output = FirstBytes(log);
  std::error_code ignored;
  std::filesystem::remove(log, ignored);
  if (!outcome.problem.empty()) {
    outcome.problem = args[0] + " " + outcome.problem;
  } else if (WIFSIGNALED(status)) {
    outcome.problem = args[0] + " was killed by signal " + std::to_string(WTERMSIG(status));
  } else if (WEXITSTATUS(status) != 0) {
    outcome.problem = args[0] + " failed (exit " + std::to_string(WEXITSTATUS(status)) + "): " + outcome.output;
  }
  outcome.ok = outcome.problem.empty();
  return outcome;
}

}  // namespace ppcbed
