#include "math/dual.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace ppcbed {
namespace {

// Richardson-extrapolated central difference: error O(h⁴).
double Derivative(const std::function<double(double)>& f, double x, double h = 1e-3) {
  auto central = [&](double s) { return (f(x + s) - f(x - s)) / (2 * s); };
  return (4 * central(h / 2) - central(h)) / 3;
}

template <class T>
T Mix(const T& x) {
  using std::abs, std::atan, std::cos, std::cosh, std::exp, std::log, std::sin, std::sinh, std::sqrt, std::tan,
      std::tanh;
  return sin(x) * exp(x) / (1.0 + x * x) + sqrt(x + 3.0) * log(x + 2.0) - tanh(x) * cos(2.0 * x) + tan(0.3 * x) +
         sinh(x) - cosh(0.5 * x) + atan(x) * abs(x - 0.25) + 2.0 - x / 3.0;
}

TEST(DualTest, EveryRuleMatchesACentralDifference) {
  for (double x : {-0.9, -0.2, 0.1, 0.7, 1.3}) {
    const Dual<double, 1> y = Mix(Dual<double, 1>::Variable(x, 0));
    EXPECT_DOUBLE_EQ(y.v, Mix(x));
    EXPECT_NEAR(y.d[0], Derivative([](double s) { return Mix(s); }, x), 1e-9) << "x = " << x;
  }
}

TEST(DualTest, NestedDualsGiveSecondAndMixedPartials) {
  using D = Dual<double, 2>;
  using DD = Dual<D, 2>;
  // f(a, b) = a² b + sin(a b)
  auto f = [](const auto& a, const auto& b) {
    using std::sin;
    return a * a * b + sin(a * b);
  };
  const double a = 0.6, b = -1.1;
  const DD x = DD::Variable(D::Variable(a, 0), 0), y = DD::Variable(D::Variable(b, 1), 1);
  const DD r = f(x, y);
  EXPECT_DOUBLE_EQ(r.v.v, f(a, b));
  EXPECT_DOUBLE_EQ(r.d[0].v, 2 * a * b + b * std::cos(a * b));               // ∂f/∂a
  EXPECT_DOUBLE_EQ(r.d[0].d[0], 2 * b - b * b * std::sin(a * b));            // ∂²f/∂a²
  EXPECT_DOUBLE_EQ(r.d[0].d[1], 2 * a + std::cos(a * b) - a * b * std::sin(a * b));  // ∂²f/∂a∂b
  EXPECT_DOUBLE_EQ(r.d[1].d[0], r.d[0].d[1]);
  EXPECT_EQ(Value(r), r.v.v);
}

}  // namespace
}  // namespace ppcbed
