// How TieredProgram compiles (tiered_program.h): set once by the front end (the CLI reads it
// from the environment, CompileSettingsFromEnvironment), before the first controller is made;
// a library user who sets nothing gets Defaults().
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ppcbed {

struct CompileSettings {
  enum class Mode { kOff, kWhenItPays, kNow };
  Mode mode = Mode::kWhenItPays;
  // The compiler and any leading words (`ccache cc`); empty: the compiler ppcbed was built with.
  std::vector<std::string> compiler;
  // The private cache folder (program_cache.h); empty: none, objects live for the process only.
  std::filesystem::path cache_folder;
  std::uintmax_t cache_limit_bytes = 256u << 20;  // the oldest objects go beyond it
  double timeout_seconds = 60;  // a compiler still running then is killed; the program stays interpreted
  const std::atomic<bool>* stop = nullptr;  // SIGINT/SIGTERM: a compile in progress is killed
  // Told once per process and problem when compiling fails or the cache cannot be used.
  std::function<void(const std::string&)> warn;

  // Defaults: compile when it pays, the build's compiler, DefaultCacheFolder().
  static CompileSettings Defaults();
};

// $XDG_CACHE_HOME/ppcbed, else $HOME/.cache/ppcbed, else the account's home (getpwuid) /.cache/
// ppcbed; empty when there is no home at all (never a shared folder such as /tmp).
std::filesystem::path DefaultCacheFolder();

// Defaults() overridden by PPCBED_COMPILE (off|auto|now; also 0/no/false for off), PPCBED_CC
// (split at spaces), PPCBED_CACHE_DIR, PPCBED_CACHE_MAX_MB and PPCBED_COMPILE_TIMEOUT (seconds).
// Throws InputError naming the variable and what it accepts.
CompileSettings CompileSettingsFromEnvironment();

// The process's settings: those last set, else Defaults(). Programs made earlier keep theirs.
void SetCompileSettings(const CompileSettings& settings);
CompileSettings CurrentCompileSettings();

// "off", "auto" or "now".
std::string ModeName(CompileSettings::Mode mode);

}  // namespace ppcbed
