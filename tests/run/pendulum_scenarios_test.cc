// The pendulum's shipped scenarios (scenarios/pendulum/, models/pendulum.xml) on MuJoCo: what
// each controller does when the saturation decides which references are feasible.
#include <gtest/gtest.h>

#include <cmath>

#include "captured_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::SourcePath;

testing::CapturedRun RunPendulum(const std::string& scenario, const std::vector<std::string>& sets = {}) {
  return testing::RunCaptured(SourcePath("scenarios/pendulum/" + scenario + ".yaml"), sets);
}

constexpr double kHoldableAngle = 0.6740;  // asin(ū/mgl) = asin(6/9.6138) rad

// A swing inside what ū can hold: both keep the funnel and |u| ≤ ū; the adaptive decay settles
// into Ψ∞ = 0.02 rad sooner (measured 1.92 s against 3.15 s).
TEST(PendulumScenariosTest, FeasibleSwingKeepsTheFunnelAndTheAdaptiveLawSettlesSooner) {
  const testing::CapturedRun sappc = RunPendulum("swing_sappc"), gppc = RunPendulum("swing_gppc");
  for (const auto* r : {&sappc, &gppc}) {
    ASSERT_EQ(r->metrics.status, RunStatus::kOk) << r->metrics.reason;
    EXPECT_LT(r->metrics.max_e_over_P, 1.0);
    EXPECT_LE(r->metrics.peak_abs_u, 6.0);
    EXPECT_LT(r->metrics.final_abs_e, 0.02);
  }
  ASSERT_TRUE(sappc.metrics.settling_time && gppc.metrics.settling_time);
  EXPECT_NEAR(*sappc.metrics.settling_time, 1.917, 0.01);
  EXPECT_NEAR(*gppc.metrics.settling_time, 3.149, 0.01);
}

// y_d = 1.2 rad needs 8.96 N·m against 6: under the rate reading (the funnel only shrinks) both
// leave it, the adaptive law later (1.51 s against 0.88 s). Under the literal reading δ's fall
// reopens the funnel: the run stays inside it and the arm comes to rest at the largest angle
// ū can hold, with u = ū — the relaxation the paper's abstract promises, measured.
TEST(PendulumScenariosTest, InfeasibleHoldLeavesAShrinkingFunnelAndRestsAtTheLimitInARelaxingOne) {
  const testing::CapturedRun sappc = RunPendulum("hold_infeasible_sappc"), gppc = RunPendulum("hold_infeasible_gppc");
  EXPECT_EQ(sappc.metrics.status, RunStatus::kViolated);
  EXPECT_EQ(gppc.metrics.status, RunStatus::kViolated);
  EXPECT_NEAR(sappc.metrics.end_time, 1.511, 0.01);
  EXPECT_NEAR(gppc.metrics.end_time, 0.878, 0.01);
  const testing::CapturedRun literal = RunPendulum("hold_infeasible_sappc", {"controller.psi_form=literal", "duration=20"});
  ASSERT_EQ(literal.metrics.status, RunStatus::kOk) << literal.metrics.reason;
  const auto& last = literal.trace.rows.back();
  EXPECT_NEAR(last[literal.trace.Column("x1")], kHoldableAngle, 0.005);
  EXPECT_NEAR(std::abs(last[literal.trace.Column("x2")]), 0.0, 0.01);
  EXPECT_EQ(last[literal.trace.Column("u")], 6.0);
  EXPECT_LT(std::abs(last[literal.trace.Column("e")]), last[literal.trace.Column("P")]);
}

// y_d = 2.5 rad can be held (5.75 N·m) but not reached without swinging: neither controller
// swings, so both leave the shrinking funnel (sappc at 1.13 s, gppc at 0.08 s).
TEST(PendulumScenariosTest, SwingUpPastTheHorizontalIsNotFound) {
  const testing::CapturedRun sappc = RunPendulum("swingup_sappc"), gppc = RunPendulum("swingup_gppc");
  EXPECT_EQ(sappc.metrics.status, RunStatus::kViolated);
  EXPECT_EQ(gppc.metrics.status, RunStatus::kViolated);
  EXPECT_NEAR(sappc.metrics.end_time, 1.134, 0.01);
  EXPECT_NEAR(gppc.metrics.end_time, 0.078, 0.01);
  double highest = 0;
  for (const auto& row : sappc.trace.rows) highest = std::max(highest, row[sappc.trace.Column("x1")]);
  EXPECT_LT(highest, M_PI / 2) << "the arm never passes the horizontal";
}

}  // namespace
}  // namespace ppcbed
