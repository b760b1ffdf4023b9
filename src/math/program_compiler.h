// Turns a program's C source into a loaded function: from the program cache when an intact
// object of the same source, compiler and flags is there, else by running the compiler
// (child_process.h: with the settings' timeout and stop flag) and keeping the object.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "math/compile_settings.h"

namespace ppcbed {

using ProgramFunction = void (*)(const double*, double*);

struct LoadedProgram {
  ProgramFunction function = nullptr;  // null when not found, or when compiling failed
  std::string where;                   // the object's path, when loaded
  std::string problem;                 // why compiling failed (empty when it was not tried)
};

inline constexpr const char* kProgramFunctionName = "ppcbed_program";

// Finds the object of `source` (exporting kProgramFunctionName) in the cache; when none is
// there and `compile`, compiles it. `cancel` (may be null) kills a compile, as settings.stop does.
LoadedProgram FindOrCompile(const std::string& source, const std::vector<std::string>& flags,
                            const CompileSettings& settings, bool compile, const std::atomic<bool>* cancel);

// The words that run the compiler: settings.compiler, else the compiler ppcbed was built with.
std::vector<std::string> CompilerWords(const CompileSettings& settings);

}  // namespace ppcbed
