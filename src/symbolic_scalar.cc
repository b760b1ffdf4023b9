#include "symbolic_scalar.h"

#include <bit>
#include <cmath>
#include <stdexcept>

namespace ppcbed {

namespace {

thread_local SymbolicGraph* current_graph = nullptr;

bool Commutes(SymOp op) { return op == SymOp::kAdd || op == SymOp::kMul; }
bool Unary(SymOp op) { return op != SymOp::kAdd && op != SymOp::kSub && op != SymOp::kMul && op != SymOp::kDiv; }

}  // namespace

Sym::Sym(double constant) : id(SymbolicGraph::Current().Constant(constant).id) {}

SymbolicGraph::SymbolicGraph() {
  Constant(0.0);  // node 0, what Sym() is
  Constant(1.0);
}

SymbolicGraph::Scope::Scope(SymbolicGraph* graph) : previous_(current_graph) { current_graph = graph; }
SymbolicGraph::Scope::~Scope() { current_graph = previous_; }

SymbolicGraph& SymbolicGraph::Current() {
  if (current_graph == nullptr) throw std::logic_error("a Sym operation outside a SymbolicGraph::Scope");
  return *current_graph;
}

Sym SymbolicGraph::Add(const Node& node) {
  nodes_.push_back(node);
  return Sym::Node(static_cast<int>(nodes_.size()) - 1);
}

Sym SymbolicGraph::Input() {
  Node node;
  node.op = SymOp::kInput;
  node.input = inputs_++;
  return Add(node);
}

Sym SymbolicGraph::Constant(double value) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  if (const auto found = constants_.find(bits); found != constants_.end()) return Sym::Node(found->second);
  Node node;
  node.value = value;
  const Sym s = Add(node);
  constants_.emplace(bits, s.id);
  return s;
}

bool SymbolicGraph::IsConstant(Sym s, double value) const {
  const Node& node = nodes_[static_cast<size_t>(s.id)];
  return node.op == SymOp::kConstant && node.value == value;
}

// The exact rewrites of the header; true with *out set when one applies.
bool SymbolicGraph::Simplify(SymOp op, Sym a, Sym b, Sym* out) {
  const auto constant = [&](Sym s) { return nodes_[static_cast<size_t>(s.id)].op == SymOp::kConstant; };
  if (constant(a) && (Unary(op) || constant(b))) {
    *out = Constant(ApplySymOp(op, nodes_[static_cast<size_t>(a.id)].value, nodes_[static_cast<size_t>(b.id)].value));
    return true;
  }
  const bool a0 = IsConstant(a, 0.0), b0 = IsConstant(b, 0.0);
  switch (op) {
    case SymOp::kAdd:
      if (a0 || b0) *out = a0 ? b : a;
      return a0 || b0;
    case SymOp::kSub:
      if (b0) *out = a;
      if (a0 && !b0) *out = Apply(SymOp::kNeg, b);
      return a0 || b0;
    case SymOp::kMul:
      if (a0 || b0) *out = Sym();
      else if (IsConstant(a, 1.0) || IsConstant(b, 1.0)) *out = IsConstant(a, 1.0) ? b : a;
      else if (IsConstant(a, -1.0) || IsConstant(b, -1.0)) *out = Apply(SymOp::kNeg, IsConstant(a, -1.0) ? b : a);
      else return false;
      return true;
    case SymOp::kDiv:
      if (a0) *out = Sym();
      else if (IsConstant(b, 1.0)) *out = a;
      else if (IsConstant(b, -1.0)) *out = Apply(SymOp::kNeg, a);
      else return false;
      return true;
    case SymOp::kNeg:
      if (nodes_[static_cast<size_t>(a.id)].op != SymOp::kNeg) return false;
      *out = Sym::Node(nodes_[static_cast<size_t>(a.id)].a);
      return true;
    default: return false;
  }
}

Sym SymbolicGraph::Apply(SymOp op, Sym a, Sym b) {
  if (Unary(op)) b = Sym();
  Sym simplified;
  if (Simplify(op, a, b, &simplified)) return simplified;
  if (Commutes(op) && b.id < a.id) std::swap(a, b);
  const std::uint64_t key = (static_cast<std::uint64_t>(op) << 56) ^ (static_cast<std::uint64_t>(a.id) << 28) ^
                            static_cast<std::uint64_t>(b.id);
  if (const auto found = operations_.find(key); found != operations_.end()) return Sym::Node(found->second);
  Node node;
  node.op = op;
  node.a = a.id;
  node.b = Unary(op) ? -1 : b.id;
  const Sym s = Add(node);
  operations_.emplace(key, s.id);
  return s;
}

namespace {
Sym Record(SymOp op, const Sym& a, const Sym& b = Sym()) { return SymbolicGraph::Current().Apply(op, a, b); }
}  // namespace

Sym operator+(const Sym& a, const Sym& b) { return Record(SymOp::kAdd, a, b); }
Sym operator-(const Sym& a, const Sym& b) { return Record(SymOp::kSub, a, b); }
Sym operator*(const Sym& a, const Sym& b) { return Record(SymOp::kMul, a, b); }
Sym operator/(const Sym& a, const Sym& b) { return Record(SymOp::kDiv, a, b); }
Sym operator-(const Sym& a) { return Record(SymOp::kNeg, a); }
Sym sqrt(const Sym& x) { return Record(SymOp::kSqrt, x); }
Sym exp(const Sym& x) { return Record(SymOp::kExp, x); }
Sym log(const Sym& x) { return Record(SymOp::kLog, x); }
Sym sin(const Sym& x) { return Record(SymOp::kSin, x); }
Sym cos(const Sym& x) { return Record(SymOp::kCos, x); }
Sym tan(const Sym& x) { return Record(SymOp::kTan, x); }
Sym tanh(const Sym& x) { return Record(SymOp::kTanh, x); }
Sym sinh(const Sym& x) { return Record(SymOp::kSinh, x); }
Sym cosh(const Sym& x) { return Record(SymOp::kCosh, x); }
Sym atan(const Sym& x) { return Record(SymOp::kAtan, x); }
Sym abs(const Sym& x) { return Record(SymOp::kAbs, x); }
Sym Sign(const Sym& x) { return Record(SymOp::kSign, x); }

}  // namespace ppcbed
