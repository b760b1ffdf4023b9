#include "math/program_compiler.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "base/child_process.h"
#include "math/program_cache.h"

namespace ppcbed {
namespace fs = std::filesystem;
namespace {

// The identity query is quick for any real compiler; a hung one is given this long.
constexpr double kIdentityTimeout = 10;

std::string Joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
  return text;
}

void WarnOnce(const CompileSettings& settings, const std::string& message) {
  static std::mutex mutex;
  static auto* told = new std::set<std::string>;  // never destroyed: the compile thread may outlive statics
  std::lock_guard<std::mutex> lock(mutex);
  if (settings.warn && told->insert(message).second) settings.warn(message);
}

struct Identity {
  std::string text, problem;
};

// The compiler's --version and -dumpmachine, once per process and compiler: part of the key,
// so that a cache shared between machines or compiler versions never mixes their objects.
Identity CompilerIdentity(const CompileSettings& settings, const ChildLimits& limits, const fs::path& scratch) {
  static std::mutex mutex;
  static auto* known = new std::map<std::vector<std::string>, Identity>;  // never destroyed, as above
  const std::vector<std::string> words = CompilerWords(settings);
  std::lock_guard<std::mutex> lock(mutex);
  if (auto found = known->find(words); found != known->end()) return found->second;
  Identity identity;
  for (const char* question : {"--version", "-dumpmachine"}) {
    std::vector<std::string> argv = words;
    argv.push_back(question);
    const ChildOutcome answer = RunChild(argv, scratch.string() + ".identity", limits);
    if (!answer.ok) {
      identity.problem = "cannot identify the compiler (" + Joined(argv) + "): " + answer.problem;
      if (answer.problem.find("stopped") != std::string::npos) return identity;  // not kept: ask again
      break;
    }
    identity.text += answer.output.substr(0, answer.output.find('\n')) + "\n";
  }
  return (*known)[words] = identity;
}

std::string Load(const fs::path& object, ProgramFunction* function) {
  void* handle = dlopen(object.c_str(), RTLD_NOW | RTLD_LOCAL);  // kept open for the process
  if (handle == nullptr) return std::string("cannot load ") + object.string() + ": " + dlerror();
  *function = reinterpret_cast<ProgramFunction>(dlsym(handle, kProgramFunctionName));
  return *function ? "" : object.string() + " has no " + kProgramFunctionName;
}

bool WriteSource(const fs::path& path, const std::string& source) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd < 0) return false;
  const bool ok = write(fd, source.data(), source.size()) == static_cast<ssize_t>(source.size());
  return close(fd) == 0 && ok;
}

// A private folder of this process's own (mkdtemp: 0700) for a compile without a cache.
fs::path PrivateScratchFolder() {
  std::string pattern = (fs::temp_directory_path() / "ppcbed-compile-XXXXXX").string();
  return mkdtemp(pattern.data()) ? fs::path(pattern) : fs::path();
}

std::string Compile(const std::string& source, const std::vector<std::string>& flags, const CompileSettings& settings,
                    const ChildLimits& limits, const fs::path& object) {
  const fs::path c_file = object.string() + ".c";
  if (!WriteSource(c_file, source)) return "cannot write " + c_file.string();
  std::vector<std::string> argv = CompilerWords(settings);
  argv.insert(argv.end(), flags.begin(), flags.end());
  argv.insert(argv.end(), {"-o", object.string(), c_file.string(), "-lm"});
  const ChildOutcome outcome = RunChild(argv, object.string() + ".log", limits);
  std::error_code ignored;
  fs::remove(c_file, ignored);
  if (!outcome.ok) fs::remove(object, ignored);
  if (outcome.ok) chmod(object.c_str(), 0600);  // the compiler's umask may have left it group-writable
  return outcome.problem;
}

// Compiled in a private temporary folder, loaded, and the folder removed (dlopen keeps the
// mapping): for a process whose cache cannot be used.
LoadedProgram CompileUncached(const std::string& source, const std::vector<std::string>& flags,
                              const CompileSettings& settings, const ChildLimits& limits) {
  LoadedProgram loaded;
  const fs::path folder = PrivateScratchFolder();
  if (folder.empty()) {
    loaded.problem = "cannot create a private folder to compile in";
    return loaded;
  }
  const fs::path object = folder / "program.so";
  loaded.problem = Compile(source, flags, settings, limits, object);
  if (loaded.problem.empty()) loaded.problem = ObjectFileProblem(object);
  if (loaded.problem.empty()) loaded.problem = Load(object, &loaded.function);
  loaded.where = "compiled for this process only";
  std::error_code ignored;
  fs::remove_all(folder, ignored);
  if (!loaded.problem.empty()) loaded.function = nullptr;
  return loaded;
}

LoadedProgram Find(const std::string& source, const std::vector<std::string>& flags, const CompileSettings& settings,
                   bool compile, const std::atomic<bool>* cancel) {
  const ChildLimits limits{settings.timeout_seconds, settings.stop, cancel};
  const ProgramCache cache(settings.cache_folder, settings.cache_limit_bytes);
  LoadedProgram loaded;
  if (!cache.Problem().empty()) {
    if (compile) WarnOnce(settings, "the program cache is not used: " + cache.Problem() + "; programs are compiled for each process");
    return compile ? CompileUncached(source, flags, settings, limits) : loaded;
  }
  const Identity identity =
      CompilerIdentity(settings, {kIdentityTimeout, settings.stop, cancel}, cache.ScratchPath("identity"));
  if (!identity.problem.empty()) {
    loaded.problem = identity.problem;
    return loaded;
  }
  const std::string key = Sha256Hex(source + "\n" + identity.text + Joined(flags));
  const fs::path object = cache.ObjectPath(key);
  if (cache.Verify(key).empty() && Load(object, &loaded.function).empty()) {
    cache.Touch(key);
    loaded.where = object.string();
    return loaded;
  }
  loaded.function = nullptr;
  if (!compile) return loaded;
  const fs::path scratch = cache.ScratchPath(key);
  loaded.problem = Compile(source, flags, settings, limits, scratch);
  if (loaded.problem.empty()) loaded.problem = cache.Store(key, scratch);
  if (loaded.problem.empty()) loaded.problem = cache.Verify(key);
  if (loaded.problem.empty()) loaded.problem = Load(object, &loaded.function);
  loaded.where = object.string();
  if (!loaded.problem.empty()) loaded.function = nullptr;
  return loaded;
}

}  // namespace

LoadedProgram FindOrCompile(const std::string& source, const std::vector<std::string>& flags,
                            const CompileSettings& settings, bool compile, const std::atomic<bool>* cancel) {
  LoadedProgram loaded = Find(source, flags, settings, compile, cancel);
  const bool stopped = (settings.stop && settings.stop->load()) || (cancel && cancel->load());
  if (compile && !loaded.problem.empty() && !stopped) {
    WarnOnce(settings, "compiling a controller program failed: " + loaded.problem.substr(0, 300) +
                           "; it stays interpreted (the same results, more slowly)");
  }
  return loaded;
}

std::vector<std::string> CompilerWords(const CompileSettings& settings) {
  return settings.compiler.empty() ? std::vector<std::string>{PPCBED_C_COMPILER} : settings.compiler;
}

}  // namespace ppcbed
