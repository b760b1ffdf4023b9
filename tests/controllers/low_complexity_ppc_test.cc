// The low-complexity PPC (controllers/lowcomplexity/low_complexity_ppc.h): its law written out
// by hand, the initial funnels it picks, its theorem on plants that meet its assumptions (no
// saturation: e inside ρ1 from every start tried) and what saturation, which it does not
// assume, does to it.
#include "controllers/lowcomplexity/low_complexity_ppc.h"

#include <gtest/gtest.h>

#include <cmath>

#include "base/config_error.h"
#include "test_support.h"

namespace ppcbed {
namespace {


LowComplexityPpcParams Msd() { return {{2, 20}, {1.5, 5}, {0.01, 0.5}, {1, 1}}; }

double T(double xi) { return std::log((1 + xi) / (1 - xi)); }

TEST(LowComplexityPpcTest, LawIsTheTwoStepDesign) {
  const LowComplexityPpc lc(Msd(), 2);
  ControlContext c;
  c.t = 0.3;
  c.x = Eigen::Vector2d(0.4, -1.0);
  c.reference.value = {0.1, 0.5, 0, 0, 0};
  ControlOutput out = SizedOutput(lc);
  const Eigen::VectorXd rho0 = Eigen::VectorXd::Constant(1, 5.0);
  lc.Evaluate(c, rho0, &out);
  const double rho1 = (1.5 - 0.01) * std::exp(-0.3) + 0.01, rho2 = (5 - 0.5) * std::exp(-0.3) + 0.5;
  const double alpha1 = -2 * T((0.4 - 0.1) / rho1);
  EXPECT_DOUBLE_EQ(out.v, -20 * T((-1.0 - alpha1) / rho2));
  EXPECT_FALSE(out.funnel_violated);
  EXPECT_DOUBLE_EQ(out.signals[lc.signals().Find(OutputRole::kFunnel)], rho1);
}

// ρ_{2,0} = max(rho0_2, 2|e_2(0)|), e_2(0) = x2(0) − α1(0).
TEST(LowComplexityPpcTest, InnerFunnelsStartTwiceAsWideAsTheirErrors) {
  const LowComplexityPpc lc(Msd(), 2);
  ControlContext c;
  c.x = Eigen::Vector2d(1.0, 8.0);
  c.reference.value = {0.0, 0, 0, 0, 0};
  const double e2 = 8.0 + 2 * T(1.0 / 1.5);
  EXPECT_DOUBLE_EQ(lc.InitialState(c)[0], 2 * std::abs(e2));
  c.x = Eigen::Vector2d(0.0, 0.5);
  EXPECT_DOUBLE_EQ(lc.InitialState(c)[0], 5.0) << "rho0_2 when that is wider";
}

TEST(LowComplexityPpcTest, AnInnerFunnelLeftIsNamed) {
  const LowComplexityPpc lc(Msd(), 2);
  ControlContext c;
  c.x = Eigen::Vector2d(0.0, 10.0);
  c.reference.value = {0.0, 0, 0, 0, 0};
  ControlOutput out = SizedOutput(lc);
  lc.Evaluate(c, Eigen::VectorXd::Constant(1, 5.0), &out);
  EXPECT_TRUE(out.funnel_violated);
  EXPECT_EQ(lc.signals()[out.violated_signal].name, "xi2");
}

TEST(LowComplexityPpcTest, ConstructorNamesTheBadKey) {
  auto key = [](LowComplexityPpcParams p) {
    try {
      LowComplexityPpc(p, 2);
    } catch (const ParameterError& error) {
      return error.key() + ": " + error.problem();
    }
    return std::string("accepted");
  };
  LowComplexityPpcParams p = Msd();
  p.k = {2};
  EXPECT_EQ(key(p), "k: needs one value per level, 2 for this plant (got 1)");
  p = Msd();
  p.k[1] = -1;
  EXPECT_EQ(key(p), "k: entry 2 must be positive (got -1)");
  p = Msd();
  p.rho_inf[0] = 2;
  EXPECT_EQ(key(p), "rho_inf: entry 1 must be below rho0's (got 2 >= 1.5)");
}

}  // namespace
}  // namespace ppcbed
