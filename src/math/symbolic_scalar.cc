#include "math/symbolic_scalar.h"

#include <bit>
#include <cmath>
#include <stdexcept>

namespace ppcbed {

namespace {

thread_local SymbolicGraph* current_graph = nullptr;

bool Commutes(SymOp op) { return op == SymOp::kAdd || op == SymOp::kMul; }
int Operands(SymOp op) {
  switch (op) {
    case SymOp::kAdd:
    case SymOp::kSub:
    case SymOp::kMul:
    case SymOp::kDiv:
    case SymOp::kLessEqual:
    case SymOp::kLess: return 2;
    case SymOp::kSelect: return 3;
    default: return 1;
  }
}

// ±2^k with 2^−k a double: then x / c and x · (1/c) round the same real number, for every x.
bool PowerOfTwo(double c) {
  int exponent = 0;
  return std::abs(std::frexp(c, &exponent)) == 0.5 && std::isfinite(1.0 / c);
}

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
bool SymbolicGraph::Simplify(SymOp op, Sym a, Sym b, Sym c, Sym* out) {
  const auto constant = [&](Sym s) { return nodes_[static_cast<size_t>(s.id)].op == SymOp::kConstant; };
  const auto value = [&](Sym s) { return nodes_[static_cast<size_t>(s.id)].value; };
  if (op == SymOp::kSelect) {  // a known condition, or equal sides, choose at once
    if (constant(a) || b.id == c.id) *out = (!constant(a) || value(a) != 0.0) ? b : c;
    return constant(a) || b.id == c.id;
  }
  const int operands = Operands(op);
  if (constant(a) && (operands == 1 || constant(b))) {
    *out = Constant(ApplySymOp(op, value(a), value(b)));
    return true;
  }
  const bool a0 = IsConstant(a, 0.0), b0 = IsConstant(b, 0.0);
  // x + (−y) and x − y are one IEEE operation (subtraction adds the negated operand), and a
  // negative constant is a negation: so sums of negations become differences, one node fewer.
  const auto negated = [&](Sym s, Sym* of) {
    const Node node = nodes_[static_cast<size_t>(s.id)];  // a copy: Constant() may grow nodes_
    if (node.op == SymOp::kNeg) *of = Sym::Node(node.a);
    else if (node.op == SymOp::kConstant && node.value < 0.0) *of = Constant(-node.value);
    else return false;
    return true;
  };
  Sym positive;
  switch (op) {
    case SymOp::kAdd:
      if (a0 || b0) *out = a0 ? b : a;
      else if (negated(b, &positive)) *out = Apply(SymOp::kSub, a, positive);
      else if (negated(a, &positive)) *out = Apply(SymOp::kSub, b, positive);
      else return false;
      return true;
    case SymOp::kSub:
      if (a.id == b.id) *out = Sym();  // x − x = +0 (the envelope's Taylor shift t − t)
      else if (b0) *out = a;
      else if (a0) *out = Apply(SymOp::kNeg, b);
      else if (negated(b, &positive)) *out = Apply(SymOp::kAdd, a, positive);
      else return false;
      return true;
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
      else if (constant(b) && PowerOfTwo(value(b))) *out = Apply(SymOp::kMul, a, Constant(1.0 / value(b)));
      else return false;
      return true;
    case SymOp::kNeg:
      if (nodes_[static_cast<size_t>(a.id)].op != SymOp::kNeg) return false;
      *out = Sym::Node(nodes_[static_cast<size_t>(a.id)].a);
      return true;
    default: return false;
  }
}

Sym SymbolicGraph::Apply(SymOp op, Sym a, Sym b, Sym c) {
  const int operands = Operands(op);
  if (operands < 2) b = Sym();
  if (operands < 3) c = Sym();
  Sym simplified;
  if (Simplify(op, a, b, c, &simplified)) return simplified;
  if (Commutes(op) && b.id < a.id) std::swap(a, b);
  const Key key{(static_cast<std::uint64_t>(op) << 32) | static_cast<std::uint32_t>(a.id),
                (static_cast<std::uint64_t>(static_cast<std::uint32_t>(b.id)) << 32) | static_cast<std::uint32_t>(c.id)};
  if (const auto found = operations_.find(key); found != operations_.end()) return Sym::Node(found->second);
  Node node;
  node.op = op;
  node.a = a.id;
  node.b = operands >= 2 ? b.id : -1;
  node.c = operands >= 3 ? c.id : -1;
  const Sym s = Add(node);
  operations_.emplace(key, s.id);
  return s;
}

namespace {
Sym Record(SymOp op, const Sym& a, const Sym& b = Sym(), const Sym& c = Sym()) {
  return SymbolicGraph::Current().Apply(op, a, b, c);
}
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
Sym LessEqual(const Sym& a, const Sym& b) { return Record(SymOp::kLessEqual, a, b); }
Sym Less(const Sym& a, const Sym& b) { return Record(SymOp::kLess, a, b); }
Sym IsFinite(const Sym& x) { return Record(SymOp::kIsFinite, x); }
Sym Select(const Sym& condition, const Sym& if_true, const Sym& if_false) {
  return Record(SymOp::kSelect, condition, if_true, if_false);
}

}  // namespace ppcbed
