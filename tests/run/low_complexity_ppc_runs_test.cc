// The low-complexity PPC (controllers/lowcomplexity/low_complexity_ppc.h) in whole runs of shipped scenarios.
#include "controllers/lowcomplexity/low_complexity_ppc.h"

#include <gtest/gtest.h>
#include <cmath>

#include "base/config_error.h"
#include "run/captured_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::RunCaptured;
using testing::SourcePath;

// The theorem (global, approximation-free): with no input limit, from every start whose error
// ρ1(0) = 1.5 m admits (e(0) = x1(0) + 0.6 m), at rest or moving away from the nearer edge,
// the error stays inside ρ1 (reference engine, E3's MSD and disturbance; measured max |e|/ρ1
// 0.63 to 0.98).
TEST(LowComplexityPpcTest, WithoutSaturationTheErrorStaysInItsFunnel) {
  const std::pair<double, double> starts[] = {{-1.4, 0}, {-1.4, 10}, {-0.5, 0}, {-0.5, 10},
                                              {0.6, -10}, {0.6, 0},  {0.85, -10}, {0.85, 0}};
  for (const auto& [x1, x2] : starts) {
    const testing::CapturedRun r =
        RunCaptured(SourcePath("scenarios/paper/e3_lcppc.yaml"),
                    {"engine=ode", "ode.input_limit=.inf", "initial.x1=" + std::to_string(x1),
                     "initial.x2=" + std::to_string(x2)});
    EXPECT_EQ(r.metrics.status, RunStatus::kOk) << x1 << ", " << x2 << ": " << r.metrics.reason;
    EXPECT_LT(r.metrics.max_e_over_P, 1.0);
    EXPECT_LT(r.metrics.final_abs_e, 0.01);
  }
}

// Where the theorem and the computer part: from x1(0) = 0.6 m moving at 10 m/s towards the
// edge (e(0) = 1.2 m of ρ1(0) = 1.5 m), ξ2 must stay below 1 while α1 = −k1 T(ξ1) plunges;
// the proof's bound on T(ξ2) grows like 1/(1 − ξ1), here into the thousands, so 1 − ξ2 must be
// about e^{−1000}, far below double precision. The funnel is left at 0.028 s in the continuous-time loop too
// (measured), with |u| never above 42 N: the log barrier is too weak to be represented.
TEST(LowComplexityPpcTest, ALogBarrierTheTheoremNeedsIsBeyondDoublePrecision) {
  for (const char* continuous : {"false", "true"}) {
    const testing::CapturedRun r = RunCaptured(
        SourcePath("scenarios/paper/e3_lcppc.yaml"),
        {"engine=ode", "ode.input_limit=.inf", "initial.x1=0.6", "initial.x2=10", std::string("ode.continuous=") + continuous});
    EXPECT_EQ(r.metrics.status, RunStatus::kViolated) << continuous;
    EXPECT_LT(r.metrics.end_time, 0.03) << continuous;
    EXPECT_LT(r.metrics.peak_abs_v, 50.0) << continuous;
  }
}

// Saturation is outside its theory: E3 on MuJoCo with |u| ≤ 20 N keeps the funnel at l = 1/s
// (the shipped scenario), and loses the inner one at l = 2/s (measured: ξ2 at 0.759 s), where
// the same law without the limit keeps it.
TEST(LowComplexityPpcTest, SaturationItDoesNotModelBreaksAFasterFunnel) {
  const std::string e3 = SourcePath("scenarios/paper/e3_lcppc.yaml");
  EXPECT_EQ(RunCaptured(e3).metrics.status, RunStatus::kOk);
  const testing::CapturedRun fast = RunCaptured(e3, {"controller.decay=[2, 2]"});
  EXPECT_EQ(fast.metrics.status, RunStatus::kViolated);
  EXPECT_EQ(fast.metrics.failure_signal, "xi2");
  EXPECT_NEAR(*fast.metrics.failure_time, 0.759, 0.005);
  EXPECT_EQ(RunCaptured(e3, {"controller.decay=[2, 2]", "engine=ode", "ode.input_limit=.inf"}).metrics.status,
            RunStatus::kOk);
}

}  // namespace
}  // namespace ppcbed
