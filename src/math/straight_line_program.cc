#include "math/straight_line_program.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ppcbed {

StraightLineProgram::StraightLineProgram(const SymbolicGraph& graph, const std::vector<Sym>& outputs)
    : inputs_(graph.inputs()) {
  const std::vector<SymbolicGraph::Node>& nodes = graph.nodes();
  // Operands precede their operations, so one backward pass marks everything the outputs read.
  std::vector<char> needed(nodes.size(), 0);
  for (const Sym& s : outputs) needed[static_cast<size_t>(s.id)] = 1;
  for (size_t i = nodes.size(); i-- > 0;) {
    if (!needed[i]) continue;
    if (nodes[i].a >= 0) needed[static_cast<size_t>(nodes[i].a)] = 1;
    if (nodes[i].b >= 0) needed[static_cast<size_t>(nodes[i].b)] = 1;
    if (nodes[i].c >= 0) needed[static_cast<size_t>(nodes[i].c)] = 1;
  }
  std::vector<std::int32_t> slot(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].op == SymOp::kInput) slot[i] = nodes[i].input;
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!needed[i] || nodes[i].op != SymOp::kConstant) continue;
    slot[i] = inputs_ + static_cast<std::int32_t>(constants_.size());
    constants_.push_back(nodes[i].value);
  }
  const auto first_result = static_cast<std::int32_t>(inputs_ + static_cast<int>(constants_.size()));
  for (size_t i = 0; i < nodes.size(); ++i) {
    const SymbolicGraph::Node& node = nodes[i];
    if (!needed[i] || node.op == SymOp::kConstant || node.op == SymOp::kInput) continue;
    const std::int32_t a = slot[static_cast<size_t>(node.a)];
    const std::int32_t b = node.b >= 0 ? slot[static_cast<size_t>(node.b)] : a;
    const std::int32_t c = node.c >= 0 ? slot[static_cast<size_t>(node.c)] : a;
    slot[i] = first_result + static_cast<std::int32_t>(code_.size());
    code_.push_back({node.op, a, b, c});
  }
  for (const Sym& s : outputs) outputs_.push_back(slot[static_cast<size_t>(s.id)]);
}

void StraightLineProgram::Run(const double* inputs, double* outputs, std::vector<double>* scratch) const {
  const size_t slots = static_cast<size_t>(inputs_) + constants_.size() + code_.size();
  if (scratch->size() < slots) scratch->resize(slots);
  double* v = scratch->data();
  std::copy(inputs, inputs + inputs_, v);
  std::copy(constants_.begin(), constants_.end(), v + inputs_);
  double* result = v + inputs_ + constants_.size();
  for (const Instruction& in : code_) *result++ = ApplySymOp(in.op, v[in.a], v[in.b], v[in.c]);
  for (size_t k = 0; k < outputs_.size(); ++k) outputs[k] = v[outputs_[k]];
}

namespace {

std::string CExpression(SymOp op, const std::string& a, const std::string& b, const std::string& c) {
  switch (op) {
    case SymOp::kAdd: return a + " + " + b;
    case SymOp::kSub: return a + " - " + b;
    case SymOp::kMul: return a + " * " + b;
    case SymOp::kDiv: return a + " / " + b;
    case SymOp::kNeg: return std::string("-").append(a);
    case SymOp::kSqrt: return std::string("sqrt(").append(a).append(")");
    case SymOp::kExp: return std::string("exp(").append(a).append(")");
    case SymOp::kLog: return std::string("log(").append(a).append(")");
    case SymOp::kSin: return std::string("sin(").append(a).append(")");
    case SymOp::kCos: return std::string("cos(").append(a).append(")");
    case SymOp::kTan: return std::string("tan(").append(a).append(")");
    case SymOp::kTanh: return std::string("tanh(").append(a).append(")");
    case SymOp::kSinh: return std::string("sinh(").append(a).append(")");
    case SymOp::kCosh: return std::string("cosh(").append(a).append(")");
    case SymOp::kAtan: return std::string("atan(").append(a).append(")");
    case SymOp::kAbs: return std::string("fabs(").append(a).append(")");
    case SymOp::kSign: return a + " >= 0 ? 1.0 : -1.0";
    case SymOp::kLessEqual: return a + " <= " + b + " ? 1.0 : 0.0";
    case SymOp::kLess: return a + " < " + b + " ? 1.0 : 0.0";
    case SymOp::kIsFinite: return std::string("isfinite(").append(a).append(") ? 1.0 : 0.0");
    case SymOp::kSelect: return a + " != 0.0 ? " + b + " : " + c;
    case SymOp::kInput:
    case SymOp::kConstant: break;
  }
  return "NAN";
}

}  // namespace

std::string StraightLineProgram::CSource(const std::string& name) const {
  std::string c = "#include <math.h>\nvoid " + name + "(const double* in, double* out) {\n";
  const auto slot = [&](std::int32_t s) {
    if (s < inputs_) return std::string("in[").append(std::to_string(s)).append("]");
    if (s < inputs_ + static_cast<int>(constants_.size())) {
      const double value = constants_[static_cast<size_t>(s - inputs_)];
      if (std::isnan(value)) return std::string("NAN");
      if (std::isinf(value)) return std::string(value > 0 ? "INFINITY" : "(-INFINITY)");
      char buffer[40];
      std::snprintf(buffer, sizeof(buffer), "%a", value);  // exact: hexadecimal
      return std::string("(") + buffer + ")";
    }
    return std::string("v").append(std::to_string(s));
  };
  std::int32_t next = inputs_ + static_cast<std::int32_t>(constants_.size());
  for (const Instruction& in : code_) {
    c += "  const double " + slot(next++) + " = " + CExpression(in.op, slot(in.a), slot(in.b), slot(in.c)) + ";\n";
  }
  for (size_t k = 0; k < outputs_.size(); ++k) c += "  out[" + std::to_string(k) + "] = " + slot(outputs_[k]) + ";\n";
  return c + "}\n";
}

}  // namespace ppcbed
