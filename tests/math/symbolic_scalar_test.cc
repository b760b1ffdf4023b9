#include "math/symbolic_scalar.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <stdexcept>

#include "math/straight_line_program.h"

namespace ppcbed {
namespace {

// Every operation a Sym records (all of Expression's functions, sign by way of abs' derivative).
template <class T>
T Mix(const T& x, const T& y) {
  using std::abs, std::atan, std::cos, std::cosh, std::exp, std::log, std::sin, std::sinh, std::sqrt, std::tan,
      std::tanh;
  return sin(x) * exp(y) / (1.0 + x * x) + sqrt(x + 3.0) * log(y + 2.0) - tanh(x) * cos(2.0 * y) + tan(0.3 * x) +
         sinh(y) - cosh(0.5 * x) + atan(x * y) * abs(x - 0.25) + 2.0 - x / 3.0 - (-y);
}

uint64_t Bits(double x) { return std::bit_cast<uint64_t>(x); }

TEST(SymbolicScalarTest, AProgramGivesTheDoubleCodesResultsBitForBit) {
  SymbolicGraph graph;
  StraightLineProgram program;
  {
    const SymbolicGraph::Scope scope(&graph);
    const Sym x = graph.Input(), y = graph.Input();
    program = StraightLineProgram(graph, {Mix(x, y)});
  }
  std::vector<double> scratch;
  for (double x : {-0.9, -0.2, 0.0, 0.25, 0.7, 1.3}) {
    for (double y : {-1.5, 0.1, 2.0}) {
      const double in[2] = {x, y};
      double out = 0;
      program.Run(in, &out, &scratch);
      EXPECT_EQ(Bits(out), Bits(Mix(x, y))) << "x=" << x << " y=" << y;
    }
  }
}

TEST(SymbolicScalarTest, RecordedDualsGiveTheDualsResultsBitForBit) {
  using D = Dual<double, 2>;
  using SD = Dual<Sym, 2>;
  SymbolicGraph graph;
  StraightLineProgram program;
  {
    const SymbolicGraph::Scope scope(&graph);
    const Sym x = graph.Input(), y = graph.Input();
    const SD r = Mix(SD::Variable(x, 0), SD::Variable(y, 1));
    program = StraightLineProgram(graph, {r.v, r.d[0], r.d[1]});
  }
  std::vector<double> scratch;
  for (double x : {-0.6, 0.1, 0.25, 1.1}) {  // both sides of |x − 0.25|'s kink, and on it
    const double y = 0.4 - x;
    const D r = Mix(D::Variable(x, 0), D::Variable(y, 1));
    const double in[2] = {x, y};
    double out[3];
    program.Run(in, out, &scratch);
    EXPECT_EQ(Bits(out[0]), Bits(r.v));
    EXPECT_EQ(Bits(out[1]), Bits(r.d[0])) << "x=" << x;
    EXPECT_EQ(Bits(out[2]), Bits(r.d[1])) << "x=" << x;
  }
}

TEST(SymbolicScalarTest, ExactRewritesAndSharedOperationsMakeNoNodes) {
  SymbolicGraph graph;
  const SymbolicGraph::Scope scope(&graph);
  const Sym x = graph.Input(), y = graph.Input();
  const size_t before = graph.nodes().size();
  EXPECT_EQ((x * 1.0).id, x.id);
  EXPECT_EQ((1.0 * x).id, x.id);
  EXPECT_EQ((x + 0.0).id, x.id);
  EXPECT_EQ((x - 0.0).id, x.id);
  EXPECT_EQ((x / 1.0).id, x.id);
  EXPECT_TRUE(graph.IsConstant(x * 0.0, 0.0));
  EXPECT_TRUE(graph.IsConstant(0.0 / x, 0.0));
  EXPECT_EQ(graph.nodes().size(), before) << "no node for an operation whose result is known";
  EXPECT_EQ((-(-x)).id, x.id);
  EXPECT_EQ((x * y).id, (y * x).id) << "IEEE multiplication commutes";
  EXPECT_EQ((x + y).id, (y + x).id);
  EXPECT_NE((x - y).id, (y - x).id);
  EXPECT_EQ((0.0 - y).id, (-y).id);
  EXPECT_EQ((x * -1.0).id, (-x).id);
  EXPECT_TRUE(graph.IsConstant(Sym(2.0) * Sym(3.0) + 1.0, 7.0)) << "constants fold at once";
  EXPECT_EQ(graph.nodes().size(), before + 6 + 5)
      << "one node each for −x, x·y, x+y, x−y, y−x and −y, and for the new constants −1, 2, 3, 6 and 7";
}

// Subtraction is the addition of the negated operand in IEEE arithmetic, so a sum with a
// negation (or a negative constant) is recorded as a difference, one node fewer; and x − x is
// +0 (for every finite x). The program still gives the double code's bits, signed zeros,
// infinities and subnormals included.
TEST(SymbolicScalarTest, SumsOfNegationsAreDifferences) {
  SymbolicGraph graph;
  StraightLineProgram program;
  {
    const SymbolicGraph::Scope scope(&graph);
    const Sym x = graph.Input(), y = graph.Input();
    EXPECT_EQ((x + (-y)).id, (x - y).id);
    EXPECT_EQ(((-x) + y).id, (y - x).id);
    EXPECT_EQ((x - (-y)).id, (x + y).id);
    EXPECT_EQ((x + (-2.5)).id, (x - 2.5).id);
    EXPECT_EQ((x - (-2.5)).id, (x + 2.5).id);
    EXPECT_TRUE(graph.IsConstant(x - x, 0.0));
    program = StraightLineProgram(graph, {x + (-y), (-x) + y, x - (-y), x + (-2.5), x - (-2.5)});
  }
  EXPECT_EQ(program.operations(), 5) << "x−y, y−x, x+y, x−2.5, x+2.5: no negation left";
  const double values[] = {0.0, -0.0, 1.5, -3.25, 5e-324, -5e-324, 1e308, INFINITY, -INFINITY};
  std::vector<double> scratch;
  for (double x : values) {
    for (double y : values) {
      const double in[2] = {x, y}, expected[5] = {x + (-y), (-x) + y, x - (-y), x + (-2.5), x - (-2.5)};
      double out[5];
      program.Run(in, out, &scratch);
      for (int k = 0; k < 5; ++k) {
        if (std::isnan(expected[k])) {
          EXPECT_TRUE(std::isnan(out[k])) << k << " x=" << x << " y=" << y;
        } else {
          EXPECT_EQ(Bits(out[k]), Bits(expected[k])) << k << " x=" << x << " y=" << y;
        }
      }
    }
  }
}

// x / 2^k and x · 2^−k are the same correctly rounded number for every x (subnormal, infinite
// and NaN included), so the recording multiplies; any other divisor, or a power of two whose
// reciprocal is not a double (2^−1074), stays a division.
TEST(SymbolicScalarTest, DivisionsByPowersOfTwoAreMultiplications) {
  const double divisors[] = {2.0, -0.5, 0x1p-1022, 0x1p1023, 6.0, 0x1p-1074};
  const bool multiplies[] = {true, true, true, true, false, false};
  SymbolicGraph graph;
  std::vector<Sym> quotients;
  const SymbolicGraph::Scope scope(&graph);
  const Sym x = graph.Input();
  for (double c : divisors) quotients.push_back(x / c);
  for (size_t k = 0; k < quotients.size(); ++k) {
    const SymOp op = graph.nodes()[static_cast<size_t>(quotients[k].id)].op;
    EXPECT_EQ(op, multiplies[k] ? SymOp::kMul : SymOp::kDiv) << "x / " << divisors[k];
  }
  const StraightLineProgram program(graph, quotients);
  const double values[] = {0.0, -0.0, 1.0 / 3.0, -7.5, 5e-324, -3e-310, 1e308, INFINITY, -INFINITY, NAN};
  std::vector<double> scratch;
  for (double value : values) {
    double out[6];
    program.Run(&value, out, &scratch);
    for (size_t k = 0; k < quotients.size(); ++k) {
      const double expected = value / divisors[k];
      if (std::isnan(expected)) {
        EXPECT_TRUE(std::isnan(out[k])) << value << " / " << divisors[k];
      } else {
        EXPECT_EQ(Bits(out[k]), Bits(expected)) << value << " / " << divisors[k];
      }
    }
  }
}

TEST(SymbolicScalarTest, SignedZerosAreDifferentConstants) {
  SymbolicGraph graph;
  const SymbolicGraph::Scope scope(&graph);
  EXPECT_NE(Sym(0.0).id, Sym(-0.0).id);
  EXPECT_EQ(Sym(0.0).id, Sym().id);
}

TEST(SymbolicScalarTest, ProgramsKeepOnlyWhatTheirOutputsNeed) {
  SymbolicGraph graph;
  const SymbolicGraph::Scope scope(&graph);
  const Sym x = graph.Input(), y = graph.Input();
  const Sym used = sin(x) * y, unused = cos(x) * exp(y);
  EXPECT_EQ(StraightLineProgram(graph, {used}).operations(), 2);
  EXPECT_EQ(StraightLineProgram(graph, {used, unused}).operations(), 5);
  EXPECT_EQ(StraightLineProgram(graph, {x}).operations(), 0);
}

TEST(SymbolicScalarTest, RecordingNeedsAScope) {
  EXPECT_THROW(Sym(1.0), std::logic_error);
}

}  // namespace
}  // namespace ppcbed
