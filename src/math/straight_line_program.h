// A branch-free sequence of double operations compiled from a SymbolicGraph: the operations
// the chosen outputs depend on, in the order recorded, each reading up to three earlier slots.
// Running it gives what the recorded double code gives (symbolic_scalar.h), at the cost of
// one switch per operation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "math/symbolic_scalar.h"

namespace ppcbed {

class StraightLineProgram {
 public:
  StraightLineProgram() = default;
  // The operations `outputs` need; `graph.inputs()` inputs.
  StraightLineProgram(const SymbolicGraph& graph, const std::vector<Sym>& outputs);

  int inputs() const { return inputs_; }
  int outputs() const { return static_cast<int>(outputs_.size()); }
  int operations() const { return static_cast<int>(code_.size()); }

  // outputs[k] = output k at inputs[0 … inputs() − 1]; `scratch` is resized as needed (a
  // caller that runs often keeps one, so nothing is allocated per run).
  void Run(const double* inputs, double* outputs, std::vector<double>* scratch) const;

  // The program as a C function `void name(const double* in, double* out)`, one statement per
  // operation, which a C compiler keeps bit-exact unless told to contract or reassociate.
  std::string CSource(const std::string& name) const;

 private:
  struct Instruction {
    SymOp op;
    std::int32_t a, b, c;  // slots; the result goes to the next slot
  };

  int inputs_ = 0;
  std::vector<double> constants_;       // slots inputs_ … inputs_ + constants − 1
  std::vector<Instruction> code_;       // slots after the constants, in order
  std::vector<std::int32_t> outputs_;   // slot of each output
};

}  // namespace ppcbed
