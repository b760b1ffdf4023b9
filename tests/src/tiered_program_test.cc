#include "tiered_program.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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

class TieredProgramTest : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = testing::TempOut("program_cache");
    setenv("PPCBED_CACHE_DIR", cache_.c_str(), 1);
    unsetenv("PPCBED_CC");
    unsetenv("PPCBED_COMPILE");
  }
  void TearDown() override {
    unsetenv("PPCBED_CACHE_DIR");
    unsetenv("PPCBED_CC");
    unsetenv("PPCBED_COMPILE");
  }
  int CachedObjects() const {
    int count = 0;
    if (!fs::exists(cache_)) return 0;
    for (const auto& f : fs::directory_iterator(cache_)) count += f.path().extension() == ".so";
    return count;
  }
  fs::path cache_;
};

TEST_F(TieredProgramTest, CompiledRunsGiveTheInterpretersBitsAndAreKept) {
  setenv("PPCBED_COMPILE", "now", 1);
  const TieredProgram tiered(Sample(1.0));
  ExpectSameAsInterpreter(tiered);
  EXPECT_EQ(tiered.runner().rfind("compiled (", 0), 0u) << tiered.runner();
  EXPECT_EQ(CachedObjects(), 1);
  // The same source again (another controller of the same design) shares the object.
  const TieredProgram again(Sample(1.0));
  EXPECT_EQ(again.runner().rfind("compiled (", 0), 0u) << again.runner();
  EXPECT_EQ(CachedObjects(), 1);
}

TEST_F(TieredProgramTest, CompilesOnceTheInterpretedWorkWouldHavePaidForIt) {
  const TieredProgram tiered(Sample(2.0));
  const long long ops = tiered.program().operations(), runs = (TieredProgram::kCompileWork + ops - 1) / ops;
  const double in[2] = {0.3, 0.2};
  double out[3];
  for (long long k = 0; k + 1 < runs; ++k) tiered.Run(in, out);
  EXPECT_EQ(tiered.runner(), "interpreted (not yet worth compiling)");
  tiered.Run(in, out);  // the run that reaches kCompileWork compiles
  tiered.Run(in, out);  // the first compiled run is checked against the interpreter
  EXPECT_EQ(tiered.runner().rfind("compiled (", 0), 0u) << tiered.runner();
  ExpectSameAsInterpreter(tiered);
}

TEST_F(TieredProgramTest, WithoutACompilerItStaysInterpretedAndSaysWhy) {
  setenv("PPCBED_COMPILE", "now", 1);
  setenv("PPCBED_CC", "/nonexistent/cc", 1);
  const TieredProgram tiered(Sample(3.0));
  ExpectSameAsInterpreter(tiered);
  EXPECT_NE(tiered.runner().find("interpreted: compiling failed: cannot run the compiler /nonexistent/cc"),
            std::string::npos)
      << tiered.runner();
  EXPECT_FALSE(tiered.CompileNow());
  EXPECT_EQ(CachedObjects(), 0);
}

TEST_F(TieredProgramTest, AFastMathCompilerIsCaughtByTheFirstCompiledRun) {
  const fs::path wrapper = cache_ / "fast-math-cc";
  fs::create_directories(cache_);
  std::ofstream(wrapper) << "#!/bin/sh\nexec " PPCBED_TEST_C_COMPILER " \"$@\" -ffast-math\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  setenv("PPCBED_COMPILE", "now", 1);
  setenv("PPCBED_CC", wrapper.c_str(), 1);
  const TieredProgram tiered(Sample(4.0));
  ExpectSameAsInterpreter(tiered);  // (x + 1e17) − 1e17 = x under fast math
  EXPECT_NE(tiered.runner().find("disagrees with the interpreter"), std::string::npos) << tiered.runner();
}

TEST_F(TieredProgramTest, OffMeansNeverCompiled) {
  setenv("PPCBED_COMPILE", "off", 1);
  const TieredProgram tiered(Sample(5.0));
  ExpectSameAsInterpreter(tiered);
  EXPECT_EQ(tiered.runner(), "interpreted (PPCBED_COMPILE=off)");
  EXPECT_EQ(CachedObjects(), 0);
}

}  // namespace
}  // namespace ppcbed
