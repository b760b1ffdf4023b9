// The MSD behind a first-order actuator (models/msd_lag.xml, n = 3, x3 = the activation) under
// E3's task on MuJoCo: Theorem 3's claims on every control update for the adaptive law, and
// the constant δ = 3 leaving its funnel (E3's claim again, with the lag).
#include <gtest/gtest.h>

#include <cmath>

#include "captured_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::SourcePath;

TEST(MsdLagScenariosTest, AdaptiveLawKeepsTheFunnelThroughTheLag) {
  const testing::CapturedRun r = testing::RunCaptured(SourcePath("scenarios/msd_lag/e3_sappc.yaml"));
  ASSERT_EQ(r.metrics.status, RunStatus::kOk) << r.metrics.reason;
  EXPECT_LT(r.metrics.max_e_over_P, 0.6);  // measured 0.539
  EXPECT_LT(r.metrics.final_abs_e, 0.02);
  const int u = r.trace.Column("u"), x3 = r.trace.Column("x3");
  double peak_x3 = 0;
  for (const auto& row : r.trace.rows) {
    ASSERT_LE(std::abs(row[u]), 20.0) << "t = " << row[0];
    peak_x3 = std::max(peak_x3, std::abs(row[x3]));
    double norm = 0;
    for (int j = 1; j <= 3; ++j) norm += std::pow(row[r.trace.Column("theta_hat_" + std::to_string(j))], 2);
    ASSERT_LE(std::sqrt(norm), 30.0) << "t = " << row[0];
  }
  EXPECT_LE(peak_x3, 20.0) << "the force never exceeds what the saturated command can build";
}

TEST(MsdLagScenariosTest, ConstantDecayLeavesTheFunnel) {
  const testing::CapturedRun r = testing::RunCaptured(SourcePath("scenarios/msd_lag/e3_gppc.yaml"));
  EXPECT_EQ(r.metrics.status, RunStatus::kViolated);
  EXPECT_NEAR(r.metrics.end_time, 0.118, 0.005);
}

}  // namespace
}  // namespace ppcbed
