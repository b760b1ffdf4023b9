// E3's task on the MSD with Coulomb friction and an end stop (models/msd_friction.xml): physics
// the controllers' model lacks, with no reference-engine twin. Both controllers keep their
// funnels; the mismatch they face is measured against the frictionless MSD they assume (the
// scenario's `ode:` section).
#include <gtest/gtest.h>

#include <cmath>

#include "captured_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::MaxAbsDifference;
using testing::SourcePath;

// (controller, max |e|/P with friction, the frictionless model's, least |Δx1| against it)
struct FrictionCase {
  std::string controller;
  double max_e_over_P, frictionless_max_e_over_P, mismatch;
};

class MsdFrictionScenariosTest : public ::testing::TestWithParam<FrictionCase> {};

TEST_P(MsdFrictionScenariosTest, FunnelKeptDespiteTheUnmodelledFriction) {
  const FrictionCase& c = GetParam();
  const std::string file = SourcePath("scenarios/msd_friction/e3_" + c.controller + ".yaml");
  const testing::CapturedRun real = testing::RunCaptured(file);
  const testing::CapturedRun assumed = testing::RunCaptured(file, {"engine=ode"});
  ASSERT_EQ(real.metrics.status, RunStatus::kOk) << real.metrics.reason;
  ASSERT_EQ(assumed.metrics.status, RunStatus::kOk) << assumed.metrics.reason;
  EXPECT_NEAR(real.metrics.max_e_over_P, c.max_e_over_P, 0.005);
  EXPECT_NEAR(assumed.metrics.max_e_over_P, c.frictionless_max_e_over_P, 0.005);
  EXPECT_LT(real.metrics.final_abs_e, 0.01) << "|e| < Ψ∞ at the end, friction or not";
  const double mismatch = MaxAbsDifference(real.trace.Values("x1"), assumed.trace.Values("x1"));
  EXPECT_GT(mismatch, c.mismatch) << "the friction moves the trajectory by centimetres";
  RecordProperty("max_abs_dx1_m", FormatDouble(mismatch));
  double lowest = 0;
  for (double x : real.trace.Values("x1")) lowest = std::min(lowest, x);
  EXPECT_GT(lowest, -0.7) << "E3's reference (down to −0.6 m) keeps clear of the stop";
}

INSTANTIATE_TEST_SUITE_P(E3, MsdFrictionScenariosTest,
                         ::testing::Values(FrictionCase{"sappc", 0.421, 0.415, 0.04},
                                           FrictionCase{"gppc", 0.976, 0.957, 0.09}),
                         [](const auto& test_info) { return test_info.param.controller; });

}  // namespace
}  // namespace ppcbed
