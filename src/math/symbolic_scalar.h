// A scalar type that records the operations done on it, so that templated numeric code (the
// backstepping recursion on nested dual numbers, a regressor's Expression) runs once on Sym
// to write down every double operation it would do, and later runs as a StraightLineProgram
// (straight_line_program.h) without the dual numbers' bookkeeping.
//
// Recording keeps the program exact: a node is made only for an operation the double code
// would perform, and the only rewrites are those IEEE arithmetic makes exact for finite
// values: x + 0 = x, x − 0 = x, 0 − x = −x, x − x = 0, x + (−y) = x − y, x − (−y) = x + y,
// x·1 = x, x·(−1) = −x, x·0 = 0, x/1 = x, 0/x = 0, x/2^k = x·2^−k (exact for every x), −(−x) = x,
// and operations on constants done at once (by the same double operation). Equal
// operations on equal operands are one node (a·b and b·a too: IEEE + and · commute). So a
// program gives the double code's results bit for bit, up to the sign of a zero and the
// values a non-finite operand or a zero divisor would have spread (x·0 with x = ∞, 0/x with
// x = 0). Nested duals repeat each mixed partial and carry many derivatives that are
// identically zero; the recording keeps one node for each. Branches are written as Select()
// on comparisons (dual.h), which record both sides.
//
// A graph is made current for its thread by SymbolicGraph::Scope; a Sym is an index into it.
#pragma once

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "math/dual.h"

namespace ppcbed {

enum class SymOp : std::uint8_t {
  kInput, kConstant, kAdd, kSub, kMul, kDiv, kNeg, kSqrt, kExp, kLog, kSin, kCos, kTan, kTanh, kSinh, kCosh,
  kAtan, kAbs, kSign,
  kLessEqual, kLess, kIsFinite,  // 1 or 0
  kSelect                        // a ≠ 0 ? b : c
};

// The double operation of each SymOp (b and c are ignored where unused): what the
// program runs and what recording folds constants with, so that both agree to the bit.
// Inputs and constants are not operations (NaN).
inline double ApplySymOp(SymOp op, double a, double b, double c = 0.0) {
  switch (op) {
    case SymOp::kAdd: return a + b;
    case SymOp::kSub: return a - b;
    case SymOp::kMul: return a * b;
    case SymOp::kDiv: return a / b;
    case SymOp::kNeg: return -a;
    case SymOp::kSqrt: return std::sqrt(a);
    case SymOp::kExp: return std::exp(a);
    case SymOp::kLog: return std::log(a);
    case SymOp::kSin: return std::sin(a);
    case SymOp::kCos: return std::cos(a);
    case SymOp::kTan: return std::tan(a);
    case SymOp::kTanh: return std::tanh(a);
    case SymOp::kSinh: return std::sinh(a);
    case SymOp::kCosh: return std::cosh(a);
    case SymOp::kAtan: return std::atan(a);
    case SymOp::kAbs: return std::abs(a);
    case SymOp::kSign: return Sign(a);
    case SymOp::kLessEqual: return a <= b ? 1.0 : 0.0;
    case SymOp::kLess: return a < b ? 1.0 : 0.0;
    case SymOp::kIsFinite: return std::isfinite(a) ? 1.0 : 0.0;
    case SymOp::kSelect: return a != 0.0 ? b : c;
    case SymOp::kInput:
    case SymOp::kConstant: break;
  }
  return std::nan("");
}

struct Sym {
  int id = 0;  // node 0 of every graph is the constant 0
  Sym() = default;
  Sym(double constant);  // NOLINT: constants convert implicitly, as for Dual
  static Sym Node(int id) {
    Sym s;
    s.id = id;
    return s;
  }
};

class SymbolicGraph {
 public:
  struct Node {
    SymOp op = SymOp::kConstant;
    int a = -1, b = -1, c = -1;  // operand nodes
    double value = 0.0;  // kConstant
    int input = -1;      // kInput: its index
  };

  SymbolicGraph();
  // Makes `graph` the one that Sym operations on this thread record into, until destroyed.
  class Scope {
   public:
    explicit Scope(SymbolicGraph* graph);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    SymbolicGraph* previous_;
  };
  // Throws std::logic_error when no Scope is open on this thread.
  static SymbolicGraph& Current();

  Sym Input();  // the next input, numbered from 0
  int inputs() const { return inputs_; }
  Sym Constant(double value);
  Sym Apply(SymOp op, Sym a, Sym b = Sym(), Sym c = Sym());

  const std::vector<Node>& nodes() const { return nodes_; }
  bool IsConstant(Sym s, double value) const;

 private:
  Sym Add(const Node& node);
  bool Simplify(SymOp op, Sym a, Sym b, Sym c, Sym* out);
  struct Key {
    std::uint64_t high, low;
    bool operator==(const Key& other) const { return high == other.high && low == other.low; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const { return std::hash<std::uint64_t>()(k.high * 0x9E3779B97F4A7C15ULL ^ k.low); }
  };

  std::vector<Node> nodes_;
  std::unordered_map<std::uint64_t, int> constants_;  // by bit pattern (−0 and +0 apart)
  std::unordered_map<Key, int, KeyHash> operations_;  // by (op, a, b, c)
  int inputs_ = 0;
};

Sym operator+(const Sym& a, const Sym& b);
Sym operator-(const Sym& a, const Sym& b);
Sym operator*(const Sym& a, const Sym& b);
Sym operator/(const Sym& a, const Sym& b);
Sym operator-(const Sym& a);
Sym sqrt(const Sym& x);
Sym exp(const Sym& x);
Sym log(const Sym& x);
Sym sin(const Sym& x);
Sym cos(const Sym& x);
Sym tan(const Sym& x);
Sym tanh(const Sym& x);
Sym sinh(const Sym& x);
Sym cosh(const Sym& x);
Sym atan(const Sym& x);
Sym abs(const Sym& x);
Sym Sign(const Sym& x);
// The recorded forms of dual.h's branch-free comparisons and selection.
Sym LessEqual(const Sym& a, const Sym& b);
Sym Less(const Sym& a, const Sym& b);
Sym IsFinite(const Sym& x);
Sym Select(const Sym& condition, const Sym& if_true, const Sym& if_false);
inline Sym DropDerivatives(const Sym& x) { return x; }

// True for Sym and any Dual nested over it: code that branches on a value asks this first,
// since a recorded value is not known until the program runs.
template <class T>
inline constexpr bool kRecorded = false;
template <>
inline constexpr bool kRecorded<Sym> = true;
template <class T, int N>
inline constexpr bool kRecorded<Dual<T, N>> = kRecorded<T>;

}  // namespace ppcbed
