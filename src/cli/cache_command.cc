// `ppcbed cache info|clean`: the compiled-program cache (program_cache.h) of the settings the
// environment gives (PPCBED_CACHE_DIR, …): where it is, whether it is used, what it holds;
// clean removes ppcbed's files from it and nothing else.
#include <CLI/CLI.hpp>

#include <iostream>

#include "base/number_format.h"
#include "cli/subcommands.h"
#include "math/compile_settings.h"
#include "math/program_cache.h"

namespace ppcbed {
namespace {

std::string Megabytes(std::uintmax_t bytes) {
  const double b = static_cast<double>(bytes);
  return b < 1048576.0 ? FormatFixed(b / 1024.0, 1) + " kB" : FormatFixed(b / 1048576.0, 1) + " MB";
}

int Cache(const std::string& action) {
  const CompileSettings settings = CurrentCompileSettings();
  const ProgramCache cache(settings.cache_folder, settings.cache_limit_bytes);
  std::cout << "folder: " << (settings.cache_folder.empty() ? "(none)" : settings.cache_folder.string()) << "\n";
  if (!cache.Problem().empty()) {
    std::cout << "not used: " << cache.Problem() << "\n";
    return 0;
  }
  if (action == "clean") {
    const ProgramCache::Usage removed = cache.Clean();
    std::cout << "removed " << removed.objects << " compiled programs and " << removed.stale_scratch
              << " leftover files of ended processes (" << Megabytes(removed.bytes) << ")\n";
    return 0;
  }
  const ProgramCache::Usage usage = cache.Measure();
  std::cout << "compiling: " << ModeName(settings.mode) << "\n"
            << "programs: " << usage.objects << ", " << Megabytes(usage.bytes) << " of at most "
            << Megabytes(settings.cache_limit_bytes) << " (the least recently used go beyond it)\n";
  if (usage.stale_scratch > 0) {
    std::cout << "leftover files of ended processes: " << usage.stale_scratch << " (ppcbed cache clean)\n";
  }
  return 0;
}

}  // namespace

Subcommand AddCacheCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand("cache", "where compiled control laws are kept: info, or clean to empty it");
  auto action = std::make_shared<std::string>("info");
  command->add_option("action", *action, "info (default) or clean")->check(CLI::IsMember({"info", "clean"}));
  return {command, [action] { return Cache(*action); }};
}

}  // namespace ppcbed
