// The properties the paper states for its transformation functions and decay-rate laws.
#include "controllers/ppc/funnel_math.h"

#include <gtest/gtest.h>

#include <limits>

namespace ppcbed::ppc {
namespace {

constexpr double kPsiInf = 0.01;
constexpr double kA = 1 - kPsiInf * kPsiInf;

TEST(FunnelMathTest, IIsStrictlyIncreasingAndInvertsEta) {
  double previous = -INFINITY;
  for (double w = -0.999; w < 0.999; w += 0.001) {
    const double value = PerformanceI(w, kA);
    EXPECT_GT(value, previous) << "w = " << w;
    previous = value;
  }
  EXPECT_EQ(PerformanceI(1.0, kA), INFINITY) << "P(0) = I(Ψ(0) = 1) = ∞";
  for (double e : {-50.0, -1.2, -1e-3, 0.0, 2e-6, 0.6, 7.0, 1e3}) {
    // I(η(e)) amplifies rounding by its condition number ≈ 1 + e²/a (1 − η² cancels).
    const double tolerance = 8 * std::numeric_limits<double>::epsilon() * (1 + e * e / kA) * std::max(1.0, std::abs(e));
    EXPECT_NEAR(PerformanceI(Eta(e, kA), kA), e, tolerance) << "e = " << e;
    EXPECT_LT(std::abs(Eta(e, kA)), 1.0);
  }
  EXPECT_DOUBLE_EQ(PerformanceI(kPsiInf, kA), kPsiInf) << "P(∞) = I(Ψ∞) = Ψ∞";
}

TEST(FunnelMathTest, SInverseInvertsSAndStaysBelowOne) {
  for (double zeta = -0.999; zeta < 0.999; zeta += 0.0137) {
    EXPECT_NEAR(SInverse(S(zeta)), zeta, 1e-12) << "ζ = " << zeta;
    EXPECT_NEAR(Mu(zeta), (S(zeta + 1e-7) - S(zeta - 1e-7)) / 2e-7, 1e-5 * Mu(zeta));
  }
  for (double mu0 : {1e-6, 0.5, 2.0, 10.0, 1e3, 1e8}) {
    EXPECT_LT(SInverse(mu0), 1.0) << "so p = I(Ψ S⁻¹(μ0)) < P = I(Ψ)";
    EXPECT_LT(PerformanceI(0.5 * SInverse(mu0), kA), PerformanceI(0.5, kA));
  }
}

TEST(FunnelMathTest, Delta1Properties) {
  const double rho1 = 25;
  EXPECT_EQ(Delta1(0.0, rho1), rho1);
  EXPECT_EQ(Delta1(1.0, rho1), 0.0);
  for (double r = 0.001; r <= 1.0; r += 0.001) {
    EXPECT_GE(Delta1(r, rho1), 0.0);
    EXPECT_LT(Delta1(r, rho1), Delta1(r - 0.001, rho1)) << "strictly decreasing on (0, 1]";
  }
}

TEST(FunnelMathTest, Delta2Properties) {
  const double rho2 = 10, p = 0.3, P = 0.8;
  EXPECT_EQ(Delta2(p, p, P, rho2), 0.0);
  double previous = 0.0;
  for (double e = p + 1e-3; e < P; e += 1e-3) {
    const double value = Delta2(e, p, P, rho2);
    EXPECT_LT(value, 0.0) << "|e| = " << e;
    EXPECT_LT(value, previous) << "decreasing on (p, P)";
    previous = value;
  }
  EXPECT_LT(Delta2(P - 1e-12, p, P, rho2), -200.0) << "→ −∞ as |e| → P";
  EXPECT_EQ(Delta2(5.0, p, double(INFINITY), rho2), 0.0) << "limit while P = ∞";
}

}  // namespace
}  // namespace ppcbed::ppc
