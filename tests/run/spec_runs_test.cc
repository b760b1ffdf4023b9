// The spec: section through the run path: the paper's envelope with gppc's own δ judges gppc
// exactly as its funnel does; the PID, which has no funnel, is judged by the same yardstick; a
// bad spec is refused by key.
#include <gtest/gtest.h>

#include "base/config_error.h"
#include "captured_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::RunCaptured;
using testing::SourcePath;

const std::vector<std::string> kPaperSpec = {"spec.type=paper", "spec.delta=3", "spec.psi_inf=0.01"};

// gppc's P is I(Ψ) with Ψ̇ = −δ(Ψ − Ψ∞) stepped exactly by the loop; the spec evaluates
// the same envelope in closed form: the two verdicts agree to rounding.
TEST(SpecRunTest, ThePapersEnvelopeWithGppcsDeltaIsGppcsFunnel) {
  const testing::CapturedRun r = RunCaptured(SourcePath("scenarios/paper/e3_gppc.yaml"), kPaperSpec);
  ASSERT_TRUE(r.metrics.spec);
  EXPECT_NEAR(r.metrics.spec->max_e_over_rho, r.metrics.max_e_over_P, 1e-9 * r.metrics.max_e_over_P);
  EXPECT_EQ(r.metrics.spec->kept, r.metrics.status == RunStatus::kOk);
}

// The saturated PD tracks E3 without a funnel of its own; against the paper's envelope it
// leaves at 0.415 s and spends 1.61 s of the 5 s outside it, at most 2.24 ρ away (measured),
// yet the run completes: a spec verdict does not end a run.
TEST(SpecRunTest, AControllerWithoutAFunnelIsJudgedByTheSpec) {
  const testing::CapturedRun r = RunCaptured(SourcePath("scenarios/msd_pd.yaml"), kPaperSpec);
  EXPECT_EQ(r.metrics.status, RunStatus::kOk);
  ASSERT_TRUE(r.metrics.spec);
  EXPECT_FALSE(r.metrics.spec->kept);
  ASSERT_TRUE(r.metrics.spec->first_exit);
  EXPECT_NEAR(*r.metrics.spec->first_exit, 0.415, 0.01);
  EXPECT_NEAR(r.metrics.spec->time_outside, 1.609, 0.01);
  EXPECT_NEAR(r.metrics.spec->max_e_over_rho, 2.238, 0.01);
  EXPECT_GT(r.metrics.effort.u_squared_integral, 0.0);
}

std::string PrepareError(const std::vector<std::string>& sets) {
  try {
    PrepareRun(SourcePath("scenarios/paper/e3_sappc.yaml"), sets);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "accepted";
}

TEST(SpecRunTest, ABadSpecIsRefusedByKey) {
  EXPECT_NE(PrepareError({"spec.type=square"}).find("spec.type"), std::string::npos);
  EXPECT_NE(PrepareError({"spec.type=exponential", "spec.rho0=1", "spec.rho_inf=2", "spec.decay=1"})
                .find("spec.rho_inf: must be below rho0"),
            std::string::npos);
  EXPECT_NE(PrepareError({"spec.type=paper", "spec.delta=3"}).find("spec.psi_inf"), std::string::npos);
  EXPECT_NE(PrepareError({"spec.type=paper", "spec.delta=3", "spec.psi_inf=1"}).find("(0, 1)"), std::string::npos);
}

}  // namespace
}  // namespace ppcbed
