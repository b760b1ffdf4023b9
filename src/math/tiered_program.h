// Runs a StraightLineProgram interpreted, and compiled to machine code once that pays: when
// the process has interpreted it for about as many operations as compiling costs (kCompileWork),
// the program's C source (StraightLineProgram::CSource) is compiled into a shared object in the
// background, while the interpreter goes on, then loaded and run from then on.
//
// - Exactness: the compiler is run with -ffp-contract=off -fno-fast-math (no fused
//   multiply-add, no reassociation; -O2 -mavx2 on a CPU with AVX2, else -O2, or -Os for
//   programs of 1000 operations and more), so the compiled program gives the interpreter's
//   results bit for bit. The first compiled run is checked against the interpreter on the same
//   inputs; a difference (a compiler set to fast math, say) keeps the interpreter and says so
//   in runner().
// - Cache: a compiled object is kept in the private cache folder (program_cache.h) under the
//   SHA-256 of its source, the compiler's identity (its --version and -dumpmachine) and the
//   flags, so later processes load it at once, after checking it is whole and unchanged.
// - Control: CompileSettings (compile_settings.h), set by the front end: off, auto (above) or
//   now (compiled at the first run, waiting for the compiler); the compiler; the cache folder;
//   a timeout after which a compiler that has not returned is killed; the stop flag, which
//   kills a compile in progress. A missing, failing or hung compiler, or an unusable cache,
//   only leaves the program interpreted (runner() says why, settings.warn is told once).
// Thread-safe: one process-wide entry per source and settings, shared by every TieredProgram
// of it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "math/compile_settings.h"
#include "math/straight_line_program.h"

namespace ppcbed {

class TieredProgram {
 public:
  // Interpreted operations after which the process compiles a program: about 0.1 s of
  // interpretation, what compiling ~1500 operations takes.
  static constexpr long long kCompileWork = 50'000'000;

  TieredProgram() = default;
  // Under CurrentCompileSettings().
  explicit TieredProgram(StraightLineProgram program);

  // outputs = the program at inputs (program().inputs() and program().outputs() doubles).
  void Run(const double* inputs, double* outputs) const;
  // The same when compiled, returning true; false, with nothing done and the run counted
  // towards compiling, while interpreted: for a caller with a faster way than the interpreter
  // to the same numbers (small programs the compiler inlines better as templates).
  bool RunCompiled(const double* inputs, double* outputs) const;

  const StraightLineProgram& program() const { return *program_; }
  // "compiled (…)" or "interpreted" (with the reason when compiling was tried, is off or under way).
  std::string runner() const;
  // Compiles now, waiting for the compiler (as mode now would at the first run); false when
  // it failed.
  bool CompileNow() const;
  // Waits until no background search or compile of this program is under way.
  void AwaitBackgroundWork() const;

  struct Entry;  // process-wide, per source (tiered_program.cc)

 private:
  void Verify(const double* inputs, double* outputs) const;
  void Account() const;

  std::shared_ptr<const StraightLineProgram> program_;
  std::shared_ptr<Entry> entry_;
};

}  // namespace ppcbed
