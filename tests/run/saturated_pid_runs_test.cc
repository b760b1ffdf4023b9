// The saturated PID (controllers/classic/saturated_pid.h) in whole runs of shipped scenarios.
#include "controllers/classic/saturated_pid.h"

#include <gtest/gtest.h>

#include "base/config_error.h"
#include "run/captured_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::RunCaptured;
using testing::SourcePath;

// The two anti-windup schemes on a saturating step (the MSD from rest to 1.5 m, kp = 900 N/m,
// kd = 60, ki = 500, |u| ≤ 20 N), measured: conditional integration settles in 0.53 s (IAE
// 0.462 m·s); back-calculation at Åström's T_t = √(T_i T_d) = 0.35 s has not settled into
// ±2 cm after 5 s (IAE 1.14): with kp·e alone far beyond ū, tracking drives ki·ι towards
// ū − kp·e, deeply negative, and the integral needs seconds to climb back. Not the textbook
// ranking; this plant's PD already saturates on its own.
TEST(SaturatedPidTest, OnASaturatingStepConditionalIntegrationBeatsBackCalculation) {
  const std::vector<std::string> step = {"reference={type: constant, value: 1.5}", "disturbance={type: none}",
                                         "initial.x1=0", "controller.ki=500"};
  std::vector<std::string> back = step;
  back.insert(back.end(), {"controller.anti_windup=back_calculation", "controller.tracking_time=0.35"});
  const RunMetrics conditional = testing::RunCaptured(testing::SourcePath("scenarios/msd_pd.yaml"), step).metrics;
  const RunMetrics tracking = testing::RunCaptured(testing::SourcePath("scenarios/msd_pd.yaml"), back).metrics;
  ASSERT_TRUE(conditional.settling_time);
  EXPECT_NEAR(*conditional.settling_time, 0.531, 0.01);
  EXPECT_NEAR(conditional.iae, 0.462, 0.005);
  EXPECT_FALSE(tracking.settling_time);
  EXPECT_NEAR(tracking.iae, 1.14, 0.01);
}

}  // namespace
}  // namespace ppcbed
