// The common yardstick (yardstick.h) on hand-made rows: the spec's verdict, time outside, first
// exit and settling into ρ∞, and the input's energy, total variation, saturated time and
// chattering, each against the number written out by hand.
#include "loop/yardstick.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ppcbed {
namespace {

PerformanceSpec Exponential() {
  PerformanceSpec spec;
  spec.type = "exponential";
  spec.rho0 = 1.0;
  spec.rho_inf = 0.1;
  spec.decay = 2.0;
  return spec;
}

TEST(PerformanceSpecTest, EnvelopesHaveTheirClosedForms) {
  const PerformanceSpec e = Exponential();
  EXPECT_DOUBLE_EQ(e.Rho(0.0), 1.0);
  EXPECT_DOUBLE_EQ(e.Rho(0.5), 0.9 * std::exp(-1.0) + 0.1);
  EXPECT_EQ(e.RhoInfinity(), 0.1);
  PerformanceSpec paper;
  paper.type = "paper";
  paper.delta = 3.0;
  paper.psi_inf = 0.01;
  EXPECT_EQ(paper.Rho(0.0), INFINITY) << "P(0) = I(1) = ∞: global PPC";
  const double psi = 0.99 * std::exp(-3.0 * 0.4) + 0.01;
  EXPECT_DOUBLE_EQ(paper.Rho(0.4), std::sqrt(1 - 1e-4) * psi / std::sqrt(1 - psi * psi));
  EXPECT_NEAR(paper.Rho(50.0), 0.01, 1e-15);
}

// Rows at T = 0.1 s: e leaves ρ at t = 0.2 and 0.3, is inside ρ∞ from 0.5 on.
TEST(YardstickTest, SpecVerdictTimeOutsideFirstExitAndSettling) {
  Yardstick y(Exponential(), 0.1);
  const std::vector<double> e = {0.5, 0.6, 0.9, -0.8, 0.2, 0.05, -0.05, 0.01};
  for (size_t k = 0; k < e.size(); ++k) y.Add(0.1 * static_cast<double>(k), e[k], 0.0, false);
  RunMetrics m;
  y.Finish(true, 0.8, 0.01, &m);
  ASSERT_TRUE(m.spec);
  const PerformanceSpec spec = Exponential();
  EXPECT_FALSE(m.spec->kept);
  EXPECT_NEAR(m.spec->time_outside, 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(*m.spec->first_exit, 0.2);
  EXPECT_DOUBLE_EQ(m.spec->max_e_over_rho, 0.8 / spec.Rho(0.3)) << "ρ(0.3) = 0.594: the largest ratio";
  EXPECT_NEAR(*m.spec->settled, 0.5, 1e-15) << "last |e| > ρ∞ at 0.4 s, so settled from 0.5 s";
}

TEST(YardstickTest, ARunThatDidNotFinishDidNotKeepTheSpec) {
  Yardstick y(Exponential(), 0.1);
  y.Add(0.0, 0.1, 0.0, false);
  RunMetrics m;
  y.Finish(false, 0.1, 0.1, &m);
  EXPECT_FALSE(m.spec->kept);
  EXPECT_FALSE(m.spec->settled);
  Yardstick none(PerformanceSpec{}, 0.1);
  none.Add(0.0, 5.0, 0.0, false);
  none.Finish(true, 0.1, 5.0, &m);
  EXPECT_FALSE(m.spec) << "no spec: section, no verdict";
}

// u = 1, 3, 2, 2, 4, 0 at T = 0.5 s: Δu = +2, −1, 0, +2, −4 → the rate's sign changes 3 times
// (a zero rate keeps the last sign), over 3 s.
TEST(YardstickTest, EffortEnergyVariationSaturationAndChattering) {
  Yardstick y(PerformanceSpec{}, 0.5);
  const std::vector<double> u = {1, 3, 2, 2, 4, 0};
  for (size_t k = 0; k < u.size(); ++k) y.Add(0.5 * static_cast<double>(k), 0.0, u[k], u[k] >= 3);
  RunMetrics m;
  y.Finish(true, 3.0, 0.0, &m);
  EXPECT_DOUBLE_EQ(m.effort.u_squared_integral, 0.5 * (1 + 9 + 4 + 4 + 16 + 0));
  EXPECT_DOUBLE_EQ(m.effort.u_total_variation, 2 + 1 + 0 + 2 + 4);
  EXPECT_DOUBLE_EQ(m.effort.time_saturated, 1.0);
  EXPECT_DOUBLE_EQ(m.effort.chattering, 3.0 / 3.0);
}

}  // namespace
}  // namespace ppcbed
