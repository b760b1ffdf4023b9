// The paper's claims on E1 and E2 as checks of what this implementation measures
// (docs/reproduction.md gives the numbers). E3/E4 claims: paper_msd_test.cc.
#include <gtest/gtest.h>

#include "run/prepared_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::SourcePath;

RunMetrics RunExperiment(const std::string& scenario, const std::vector<std::string>& sets) {
  PreparedRun run = PrepareRun(SourcePath("scenarios/paper/" + scenario + ".yaml"), sets);
  return SimulatePrepared(run, nullptr);
}

// E1 (no saturation): for the same initial error the proposed law needs a lower input peak
// than δ = 0.01, in continuous time and in the 1 ms sampled loop. The margin is small for small
// errors (0.5 % at e(0) = 0.5) and grows with the error (17 % at e(0) = 10).
TEST(PaperClaimsTest, E1ProposedNeedsALowerInputPeak) {
  for (const char* mode : {"ode.continuous=true", "ode.continuous=false"}) {
    for (double e0 : {0.5, 1.0, 2.0, 5.0, 10.0}) {
      const std::string x = "initial.x1=" + std::to_string(e0);
      const RunMetrics proposed = RunExperiment("e1_sappc", {mode, x});
      const RunMetrics fixed = RunExperiment("e1_gppc", {mode, x});
      ASSERT_EQ(proposed.status, RunStatus::kOk);
      ASSERT_EQ(fixed.status, RunStatus::kOk);
      EXPECT_LT(proposed.peak_abs_u, fixed.peak_abs_u) << mode << " e0 = " << e0;
      // Similar tracking: both settle into Ψ∞ within 10 % of each other.
      EXPECT_NEAR(*proposed.settling_time, *fixed.settling_time, 0.1 * *fixed.settling_time) << e0;
    }
  }
  const RunMetrics proposed = RunExperiment("e1_sappc", {"initial.x1=10", "ode.continuous=true"});
  const RunMetrics fixed = RunExperiment("e1_gppc", {"initial.x1=10", "ode.continuous=true"});
  EXPECT_LT(proposed.peak_abs_u, 0.85 * fixed.peak_abs_u);
}

// E2 (ū = 20, open-loop unstable): x1(0) = 5 m is lost by δ = 0.05 and kept by the proposed
// controller; 4 m is kept by both, 6 m by neither (limits 5.43 m and 4.53 m).
TEST(PaperClaimsTest, E2HasAStateOnlyTheProposedHandles) {
  EXPECT_EQ(RunExperiment("e2_sappc", {"initial.x1=5"}).status, RunStatus::kOk);
  EXPECT_EQ(RunExperiment("e2_gppc", {"initial.x1=5"}).status, RunStatus::kViolated);
  EXPECT_EQ(RunExperiment("e2_sappc", {"initial.x1=4"}).status, RunStatus::kOk);
  EXPECT_EQ(RunExperiment("e2_gppc", {"initial.x1=4"}).status, RunStatus::kOk);
  EXPECT_NE(RunExperiment("e2_sappc", {"initial.x1=6"}).status, RunStatus::kOk);
  EXPECT_NE(RunExperiment("e2_gppc", {"initial.x1=6"}).status, RunStatus::kOk);
}

// E2 over the plane of initial states (`ppcbed sweep`, 81 × 81 over [−8, 8]²): the proposed
// controller keeps 730 states the baseline loses, but the baseline keeps 92 the proposed loses,
// e.g. (6.4, −7.2): the proposed region is larger, not a superset.
TEST(PaperClaimsTest, E2ProposedRegionIsLargerButNotASuperset) {
  EXPECT_EQ(RunExperiment("e2_gppc", {"initial.x1=6.4", "initial.x2=-7.2"}).status, RunStatus::kOk);
  EXPECT_EQ(RunExperiment("e2_sappc", {"initial.x1=6.4", "initial.x2=-7.2"}).status, RunStatus::kViolated);
}

// E2, "for the same initial error the proposed converges faster": from x1(0) = 1 m it settles
// into Ψ∞ = 0.05 first (0.776 s against 0.804 s).
TEST(PaperClaimsTest, E2ProposedSettlesFirstFromTheSameState) {
  const RunMetrics proposed = RunExperiment("e2_sappc", {"initial.x1=1"});
  const RunMetrics fixed = RunExperiment("e2_gppc", {"initial.x1=1"});
  ASSERT_TRUE(proposed.settling_time && fixed.settling_time);
  EXPECT_LT(*proposed.settling_time, *fixed.settling_time);
}

// The reading of θ̂̇ in v (derivation.md §7.5) moves E2's limits: with Table II's Γτ2 the
// proposed controller keeps x1(0) = 7.5 m, which it loses with the projected update (limit
// 7.95 m against 5.43 m); the baseline barely moves (4.535 against 4.527 m). Only the projection
// makes them differ: from 1 m, where θ̂ stays inside the ball, the runs are identical.
TEST(PaperClaimsTest, E2LimitsDependOnTheAdaptationTerm) {
  const std::string table = "controller.adaptation_term=table";
  EXPECT_EQ(RunExperiment("e2_sappc", {"initial.x1=7.5", table}).status, RunStatus::kOk);
  EXPECT_EQ(RunExperiment("e2_sappc", {"initial.x1=7.5"}).status, RunStatus::kViolated);
  EXPECT_EQ(RunExperiment("e2_gppc", {"initial.x1=5", table}).status, RunStatus::kViolated);
  const RunMetrics a = RunExperiment("e2_sappc", {"initial.x1=1", table});
  const RunMetrics b = RunExperiment("e2_sappc", {"initial.x1=1"});
  EXPECT_EQ(a.iae, b.iae);
  EXPECT_EQ(a.peak_abs_v, b.peak_abs_v);
}

// Ablations (`ppcbed paper`, "What earns each claim"): the comparison again without the
// mechanism the claim credits. ϱ1 = 1e-6 keeps δ below 1e-5: the δ law is off.
constexpr const char* kRho1Off = "controller.rho1=1e-6";

// E1's lower input peak survives with the law off: it comes from δ(0) = 0 against the
// baseline's δ = 0.01 from t = 0, not from the adaptation (e(0) = 10: 45.1 against 54.5 N).
TEST(PaperAblationTest, E1LowerPeakDoesNotNeedTheDeltaLaw) {
  for (double e0 : {0.5, 10.0}) {
    const std::string x = "initial.x1=" + std::to_string(e0);
    const RunMetrics off = RunExperiment("e1_sappc", {x, "ode.continuous=false", kRho1Off});
    const RunMetrics fixed = RunExperiment("e1_gppc", {x, "ode.continuous=false"});
    ASSERT_EQ(off.status, RunStatus::kOk);
    EXPECT_LT(off.peak_abs_u, fixed.peak_abs_u) << e0;
  }
}

// E2: a small enough fixed δ handles states the proposed controller loses (limit 8.25 m
// against 5.43 m): the claim holds for the paper's δ = 0.05 only.
TEST(PaperAblationTest, E2SmallFixedDeltaSurvivesFartherThanTheProposed) {
  EXPECT_EQ(RunExperiment("e2_gppc", {"initial.x1=8", "controller.delta=1e-6"}).status, RunStatus::kOk);
  EXPECT_NE(RunExperiment("e2_sappc", {"initial.x1=8"}).status, RunStatus::kOk);
}

// E3/E4: with the law off the proposed controller loses to the baseline — the δ law earns
// these claims (E3 settling 3.0 s against 1.34 s; E4 IAE 0.033 against 0.0084 m·s).
TEST(PaperAblationTest, E3AndE4AreEarnedByTheDeltaLaw) {
  const RunMetrics e3_off = RunExperiment("e3_sappc", {kRho1Off});
  const RunMetrics e3_fixed = RunExperiment("e3_gppc", {});
  ASSERT_EQ(e3_off.status, RunStatus::kOk);
  ASSERT_TRUE(e3_off.settling_time && e3_fixed.settling_time);
  EXPECT_GT(*e3_off.settling_time, *e3_fixed.settling_time);
  const RunMetrics e4_off = RunExperiment("e4_sappc", {kRho1Off});
  const RunMetrics e4_fixed = RunExperiment("e4_gppc", {});
  ASSERT_EQ(e4_off.status, RunStatus::kOk);
  EXPECT_GT(e4_off.iae, e4_fixed.iae);
}

}  // namespace
}  // namespace ppcbed
