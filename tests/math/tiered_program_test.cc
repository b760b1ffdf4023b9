#include "math/tiered_program.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include <sys/stat.h>
#include <unistd.h>

#include "base/input_error.h"
#include "math/program_cache.h"
#include "test_support.h"

namespace ppcbed {
namespace {

namespace fs = std::filesystem;

// Σ_k sin(k·x) y^k / (k + tag) − (x + 1e17) + 1e17: `tag` makes each test's program its own
// (the process shares one entry per source); the last terms differ under fast math.
StraightLineProgram Sample(double tag) {
  SymbolicGraph graph;
  const SymbolicGraph::Scope scope(&graph);
  const Sym x = graph.Input(), y = graph.Input();
  Sym sum(0.0), power(1.0);
  for (int k = 1; k <= 8; ++k) {
    power = power * y;
    sum = sum + sin(x * static_cast<double>(k)) * power / (k + tag);
  }
  const Sym big(1e17);
  return StraightLineProgram(graph, {sum, (x + big) - big, sqrt(abs(x)) * Sign(y)});
}

void ExpectSameAsInterpreter(const TieredProgram& tiered) {
  std::vector<double> scratch;
  for (double x : {-1.5, -0.3, 0.0, 0.4, 2.0}) {
    for (double y : {-0.7, 0.5}) {
      const double in[2] = {x, y};
      double a[3], b[3];
      tiered.Run(in, a);
      tiered.program().Run(in, b, &scratch);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(std::bit_cast<uint64_t>(a[k]), std::bit_cast<uint64_t>(b[k])) << k;
    }
  }
}


using Mode = CompileSettings::Mode;

class TieredProgramTest : public ::testing::Test {
 protected:
  void SetUp() override { cache_ = testing::TempOut("program_cache"); }
  void Use(Mode mode, std::vector<std::string> compiler = {}) { settings_.emplace(cache_, mode, std::move(compiler)); }
  int Count(const std::string& extension) const {
    int count = 0;
    if (!fs::exists(cache_)) return 0;
    for (const auto& f : fs::directory_iterator(cache_)) count += f.path().extension() == extension;
    return count;
  }
  int Files() const {
    return fs::exists(cache_) ? static_cast<int>(std::distance(fs::directory_iterator(cache_), fs::directory_iterator())) : 0;
  }
  // A shell script in a private folder beside the cache, as a compiler.
  std::string Script(const std::string& name, const std::string& body) const {
    const fs::path folder = cache_.string() + "_tools";
    fs::create_directories(folder);
    const fs::path path = folder / name;
    std::ofstream(path) << "#!/bin/sh\n" << body;
    fs::permissions(path, fs::perms::owner_all);
    testing::TempFolderJanitor::Register(folder);
    return path.string();
  }
  // Answers the identity questions as the real compiler does, then runs `compile`.
  std::string FakeCompiler(const std::string& name, const std::string& compile) const {
    return Script(name, "case \"$1\" in --version|-dumpmachine) exec " PPCBED_TEST_C_COMPILER " \"$1\";; esac\n" + compile);
  }
  fs::path cache_;
  std::optional<testing::ScopedCompileSettings> settings_;
};

TEST_F(TieredProgramTest, CompiledRunsGiveTheInterpretersBitsAndAreKept) {
  Use(Mode::kNow);
  const TieredProgram tiered(Sample(1.0));
  ExpectSameAsInterpreter(tiered);
  EXPECT_EQ(tiered.runner().rfind("compiled (", 0), 0u) << tiered.runner();
  EXPECT_EQ(Count(".so"), 1);
  EXPECT_EQ(Count(".sum"), 1) << "the object's length and SHA-256 beside it";
  EXPECT_EQ(Files(), 2) << "no scratch files left";
  EXPECT_EQ(fs::status(cache_).permissions() & fs::perms::all, fs::perms::owner_all) << "created 0700";
  // The same source again (another controller of the same design) shares the object.
  const TieredProgram again(Sample(1.0));
  EXPECT_EQ(again.runner().rfind("compiled (", 0), 0u) << again.runner();
  EXPECT_EQ(Count(".so"), 1);
}

TEST_F(TieredProgramTest, CompilesInTheBackgroundOnceTheInterpretedWorkWouldHavePaidForIt) {
  Use(Mode::kWhenItPays);
  const TieredProgram tiered(Sample(2.0));
  tiered.AwaitBackgroundWork();  // the cache is searched first: nothing there
  const long long ops = tiered.program().operations(), runs = (TieredProgram::kCompileWork + ops - 1) / ops;
  const double in[2] = {0.3, 0.2};
  double out[3];
  for (long long k = 0; k + 1 < runs; ++k) tiered.Run(in, out);
  EXPECT_EQ(tiered.runner(), "interpreted (not yet worth compiling)");
  tiered.Run(in, out);  // the run that reaches kCompileWork queues the compile
  tiered.AwaitBackgroundWork();
  tiered.Run(in, out);  // the first compiled run is checked against the interpreter
  EXPECT_EQ(tiered.runner().rfind("compiled (", 0), 0u) << tiered.runner();
  ExpectSameAsInterpreter(tiered);
}

TEST_F(TieredProgramTest, WithoutACompilerItStaysInterpretedAndSaysWhy) {
  Use(Mode::kNow, {"/nonexistent/cc"});
  const TieredProgram tiered(Sample(3.0));
  ExpectSameAsInterpreter(tiered);
  EXPECT_NE(tiered.runner().find("interpreted: compiling failed: cannot identify the compiler"), std::string::npos)
      << tiered.runner();
  EXPECT_NE(tiered.runner().find("cannot run /nonexistent/cc"), std::string::npos) << tiered.runner();
  EXPECT_FALSE(tiered.CompileNow());
  EXPECT_EQ(Count(".so"), 0);
}

TEST_F(TieredProgramTest, AFastMathCompilerIsCaughtByTheFirstCompiledRun) {
  Use(Mode::kNow, {FakeCompiler("fast-math-cc", "exec " PPCBED_TEST_C_COMPILER " \"$@\" -ffast-math\n")});
  const TieredProgram tiered(Sample(4.0));
  ExpectSameAsInterpreter(tiered);  // (x + 1e17) − 1e17 = x under fast math
  EXPECT_NE(tiered.runner().find("disagrees with the interpreter"), std::string::npos) << tiered.runner();
}

TEST_F(TieredProgramTest, OffMeansNeverCompiled) {
  Use(Mode::kOff);
  const TieredProgram tiered(Sample(5.0));
  ExpectSameAsInterpreter(tiered);
  EXPECT_EQ(tiered.runner(), "interpreted (compiling is off)");
  EXPECT_EQ(Files(), 0);
}

// A compiler that never returns is killed at the timeout; the program stays interpreted.
TEST_F(TieredProgramTest, AHungCompilerIsKilledAtTheTimeout) {
  CompileSettings settings = CompileSettings::Defaults();
  settings.cache_folder = cache_;
  settings.mode = Mode::kNow;
  settings.compiler = {FakeCompiler("hung-cc", "exec sleep 600\n")};
  settings.timeout_seconds = 0.2;
  const testing::ScopedCompileSettings keep(cache_);
  SetCompileSettings(settings);
  const TieredProgram tiered(Sample(6.0));
  ExpectSameAsInterpreter(tiered);
  EXPECT_NE(tiered.runner().find("gave no answer within 0.2 s"), std::string::npos) << tiered.runner();
  EXPECT_EQ(Files(), 0) << "its scratch files removed";
}

// A stop request (SIGINT/SIGTERM to ppcbed) kills a compile in progress at once.
TEST_F(TieredProgramTest, AStopRequestKillsTheCompiler) {
  static std::atomic<bool> stop{true};
  CompileSettings settings = CompileSettings::Defaults();
  settings.cache_folder = cache_;
  settings.mode = Mode::kNow;
  settings.compiler = {FakeCompiler("hung-cc", "exec sleep 600\n")};
  settings.stop = &stop;
  const testing::ScopedCompileSettings keep(cache_);
  SetCompileSettings(settings);
  const TieredProgram tiered(Sample(7.0));
  EXPECT_FALSE(tiered.CompileNow());
  EXPECT_NE(tiered.runner().find("stopped"), std::string::npos) << tiered.runner();
}

// A compiler that exits 0 with a cut-off object: refused before dlopen (which would SIGBUS).
TEST_F(TieredProgramTest, ATruncatedObjectFromTheCompilerIsNeverLoaded) {
  const std::string truncating = "for a; do case \"$prev\" in -o) out=$a;; esac; prev=$a; done\n" PPCBED_TEST_C_COMPILER
                                 " \"$@\" && truncate -s 4000 \"$out\"\n";
  Use(Mode::kNow, {FakeCompiler("truncating-cc", truncating)});
  const TieredProgram tiered(Sample(8.0));
  ExpectSameAsInterpreter(tiered);
  const std::string runner = tiered.runner();
  EXPECT_NE(runner.find("compiling failed: the compiled object"), std::string::npos) << runner;
  EXPECT_TRUE(runner.find("cut off") != std::string::npos || runner.find("past the end") != std::string::npos) << runner;
  EXPECT_EQ(Files(), 0);
}

TEST(ProgramCacheTest, LoadsOnlyWholeUnchangedObjectsWithTheirRecord) {
  const fs::path folder = testing::TempOut("program_cache_verify");
  const testing::ScopedCompileSettings compile(folder, Mode::kNow);
  const TieredProgram tiered(Sample(9.0));
  ASSERT_TRUE(tiered.CompileNow()) << tiered.runner();
  const ProgramCache cache(folder, 1u << 30);
  ASSERT_EQ(cache.Problem(), "");
  fs::path object;
  for (const auto& f : fs::directory_iterator(folder)) {
    if (f.path().extension() == ".so") object = f.path();
  }
  const std::string key = object.stem().string().substr(std::string("program-").size());
  EXPECT_EQ(key.size(), 64u) << "a SHA-256 key";
  EXPECT_EQ(cache.Verify(key), "");
  const std::string whole = testing::Slurp(object);
  // This process has the object loaded: its tampered copies go to a new file (a new inode), as
  // another process's would; writing into the mapped file itself would corrupt the loaded code.
  fs::copy_file(object, object.string() + ".copy");
  fs::rename(object.string() + ".copy", object);
  for (const size_t length : {size_t{1000}, size_t{4000}, size_t{8000}, whole.size() - 1}) {
    fs::resize_file(object, length);  // an interrupted copy, a full disk
    EXPECT_NE(cache.Verify(key), "") << length;
    std::ofstream(object, std::ios::binary | std::ios::trunc) << whole;
  }
  EXPECT_EQ(cache.Verify(key), "");
  std::string planted = whole;
  planted[planted.size() / 2] ^= 1;  // same length, other code
  std::ofstream(object, std::ios::binary | std::ios::trunc) << planted;
  EXPECT_NE(cache.Verify(key).find("does not match its recorded length and SHA-256"), std::string::npos);
  fs::remove(fs::path(object).replace_extension(".sum"));
  std::ofstream(object, std::ios::binary | std::ios::trunc) << whole;
  EXPECT_NE(cache.Verify(key), "") << "an object without its record is not loaded";
  EXPECT_NE(ElfProblem(whole.substr(0, 4000)), "");
  EXPECT_EQ(ElfProblem("not an object"), "not an ELF file");
  EXPECT_EQ(ElfProblem(whole), "");
}

// Beyond the size limit the least recently used objects go (never the newest); Clean removes
// ppcbed's files and nothing else.
TEST(ProgramCacheTest, EvictsBeyondItsLimitAndCleansOnlyItsOwnFiles) {
  const fs::path folder = testing::TempOut("program_cache_limit");
  CompileSettings settings = CompileSettings::Defaults();
  settings.cache_folder = folder;
  settings.mode = Mode::kNow;
  settings.cache_limit_bytes = 1;
  const testing::ScopedCompileSettings keep(folder);
  SetCompileSettings(settings);
  const TieredProgram first(Sample(10.0)), second(Sample(11.0));
  ASSERT_TRUE(first.CompileNow() && second.CompileNow()) << first.runner() << second.runner();
  const ProgramCache cache(folder, 1);
  EXPECT_EQ(cache.Measure().objects, 1);
  std::ofstream(folder / "notes.txt") << "the user's";
  const ProgramCache::Usage removed = cache.Clean();
  EXPECT_EQ(removed.objects, 1);
  EXPECT_GT(removed.bytes, 1000u);
  EXPECT_EQ(cache.Measure().bytes, 0u);
  EXPECT_TRUE(fs::exists(folder / "notes.txt"));
}

TEST(ProgramCacheTest, AFolderOthersCanWriteIsNotUsed) {
  const fs::path folder = testing::TempOut("program_cache_shared");
  fs::create_directories(folder);
  fs::permissions(folder, fs::perms::all);  // 0777, as a folder in /tmp another user made
  EXPECT_NE(ProgramCache(folder, 1u << 30).Problem().find("is writable by others (mode 0777)"), std::string::npos);
  fs::permissions(folder, fs::perms::owner_all);
  EXPECT_EQ(ProgramCache(folder, 1u << 30).Problem(), "");
  if (geteuid() == 0) {  // root can give it away, as another user's folder would be
    ASSERT_EQ(chown(folder.c_str(), 65534, 65534), 0);
    EXPECT_NE(ProgramCache(folder, 1u << 30).Problem().find("belongs to user 65534"), std::string::npos);
  }
  EXPECT_NE(ProgramCache({}, 1u << 30).Problem(), "") << "no folder: no cache";
}

// A cache folder others can write is not used: the program is compiled for this process only,
// and nothing is written into that folder.
TEST(ProgramCacheTest, ASharedFolderIsNeverWrittenNorLoadedFrom) {
  const fs::path folder = testing::TempOut("program_cache_open");
  fs::create_directories(folder);
  fs::permissions(folder, fs::perms::all);
  const testing::ScopedCompileSettings compile(folder, Mode::kNow);
  const TieredProgram tiered(Sample(12.0));
  ExpectSameAsInterpreter(tiered);
  EXPECT_EQ(tiered.runner(), "compiled (compiled for this process only)");
  EXPECT_TRUE(fs::is_empty(folder));
}

// With neither HOME nor XDG_CACHE_HOME, the account's home: never a fixed name in /tmp.
TEST(CompileSettingsTest, TheDefaultFolderIsNeverShared) {
  const std::string home = std::getenv("HOME") ? std::getenv("HOME") : "", xdg = std::getenv("XDG_CACHE_HOME") ? std::getenv("XDG_CACHE_HOME") : "";
  unsetenv("HOME");
  unsetenv("XDG_CACHE_HOME");
  const fs::path folder = DefaultCacheFolder();
  if (!home.empty()) setenv("HOME", home.c_str(), 1);
  if (!xdg.empty()) setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
  EXPECT_NE(folder.string().rfind(fs::temp_directory_path().string(), 0), 0u) << folder;
  EXPECT_EQ(folder.filename(), "ppcbed");
}

TEST(CompileSettingsTest, TheEnvironmentIsReadStrictly) {
  const auto mode_of = [](const char* value) {
    setenv("PPCBED_COMPILE", value, 1);
    const Mode mode = CompileSettingsFromEnvironment().mode;
    unsetenv("PPCBED_COMPILE");
    return mode;
  };
  for (const char* off : {"off", "OFF", "0", "no", "false"}) EXPECT_EQ(mode_of(off), Mode::kOff) << off;
  EXPECT_EQ(mode_of("now"), Mode::kNow);
  EXPECT_EQ(mode_of("auto"), Mode::kWhenItPays);
  setenv("PPCBED_COMPILE", "yes", 1);
  try {
    CompileSettingsFromEnvironment();
    ADD_FAILURE() << "PPCBED_COMPILE=yes accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "PPCBED_COMPILE: 'yes' is not one of off, auto, now (0/no/false mean off)");
  }
  unsetenv("PPCBED_COMPILE");
  setenv("PPCBED_CC", "ccache  /usr/bin/cc", 1);
  EXPECT_EQ(CompileSettingsFromEnvironment().compiler, (std::vector<std::string>{"ccache", "/usr/bin/cc"}));
  unsetenv("PPCBED_CC");
  setenv("PPCBED_COMPILE_TIMEOUT", "-1", 1);
  EXPECT_THROW(CompileSettingsFromEnvironment(), InputError);
  unsetenv("PPCBED_COMPILE_TIMEOUT");
}

}  // namespace
}  // namespace ppcbed
