// The paper's MSD experiments (E3, E4) on the MuJoCo model, through the same path as
// `ppcbed run`: what Theorem 3 and Theorem 2 claim, checked on every control update, and
// the measured failures of the variants the paper leaves open.
#include <gtest/gtest.h>

#include <cmath>

#include "prepared_run.h"
#include "test_support.h"
#include "trace_capture.h"

namespace ppcbed {
namespace {

using testing::SourcePath;


struct Outcome {
  RunMetrics metrics;
  testing::TraceCapture trace;
};

Outcome RunScenario(const std::string& scenario, const std::vector<std::string>& sets = {}) {
  PreparedRun run = PrepareRun(SourcePath("scenarios/paper/" + scenario + ".yaml"), sets);
  Outcome outcome;
  outcome.metrics = Simulate(*run.plant, *run.controller, run.options, &outcome.trace);
  return outcome;
}

// (scenario, engine): Theorems 2 and 3 on MuJoCo and on the reference engine, sampled and
// in continuous time.
class PaperMsdTest : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(PaperMsdTest, Theorems2And3Hold) {
  const auto& [scenario, engine] = GetParam();
  std::vector<std::string> sets = {"engine=" + std::string(engine == "mujoco" ? "mujoco" : "ode")};
  if (engine == "ode-continuous") sets.push_back("ode.continuous=true");
  const Outcome o = RunScenario(scenario, sets);
  const RunMetrics& m = o.metrics;
  ASSERT_EQ(m.status, RunStatus::kOk) << m.reason;
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  EXPECT_LT(m.max_e_over_P, 1.0) << "the PF is never violated";
  EXPECT_LT(m.final_abs_e, 0.01) << "|e| inside Ψ∞ at the end";
  const testing::TraceCapture& t = o.trace;
  const int u = t.Column("u"), delta = t.Column("delta"), th1 = t.Column("theta_hat_1"), th2 = t.Column("theta_hat_2");
  const bool adaptive = scenario.find("sappc") != std::string::npos;
  double max_delta = 0;
  for (const auto& row : t.rows) {
    ASSERT_LE(std::abs(row[u]), 20.0) << "t = " << row[0];
    // The norm as the projection computes it (std::hypot can differ by an ulp).
    ASSERT_LE(Eigen::Vector2d(row[th1], row[th2]).norm(), 10.0) << "‖θ̂‖ ≤ θM at t = " << row[0];
    if (adaptive && row[0] > 0) {
      ASSERT_GT(row[delta], 0.0) << "δ > 0 for t > 0, at t = " << row[0];
    }
    max_delta = std::max(max_delta, row[delta]);
  }
  if (adaptive) {
    // Bounded: δ stops changing once p ≤ Ψ∞ (proof of Theorem 2); it is frozen over the last second.
    const int delta_dot = t.Column("delta_dot");
    for (size_t k = t.rows.size() - 1000; k < t.rows.size(); ++k) ASSERT_EQ(t.rows[k][delta_dot], 0.0);
    EXPECT_LT(max_delta, 100.0);
  }
}

INSTANTIATE_TEST_SUITE_P(E3E4, PaperMsdTest,
                         ::testing::Combine(::testing::Values("e3_sappc", "e3_gppc", "e4_sappc", "e4_gppc"),
                                            ::testing::Values("mujoco", "ode", "ode-continuous")),
                         [](const auto& test_info) {
                           std::string name = std::get<0>(test_info.param) + "_" + std::get<1>(test_info.param);
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Measured, not assumed (docs/derivation.md, "Options"): with Table II's nonlinear damping
// the gains grow like β⁴ and the sampled loop blows up, at 1 ms and at 0.1 ms control periods:
// the command reaches 1e200 and more, then the funnel is left or v overflows.
TEST(PaperMsdVariantsTest, NonlinearDampingFailsAtPracticalControlRates) {
  for (const char* scenario : {"e3_sappc", "e4_sappc", "e3_gppc", "e4_gppc"}) {
    for (const char* period : {"0.001", "0.0001"}) {
      const Outcome o = RunScenario(scenario, {"controller.nonlinear_damping=true", std::string("physics.timestep=") + period,
                                               std::string("control_period=") + period});
      EXPECT_NE(o.metrics.status, RunStatus::kOk) << scenario << " at " << period << " s";
      EXPECT_GT(o.metrics.peak_abs_v, 1e100) << scenario << " at " << period << " s";
      EXPECT_LT(*o.metrics.failure_time, 1.0);
    }
  }
}

// The literal reading of (5), Ψ = (1 − Ψ∞)exp(−δ(t)·t) + Ψ∞, makes Ψ̇ carry δ̇·t. On E3 it
// survives, but with |e|/P up to 0.988 (0.415 with the rate form), a command peak of 3e6 N
// (400 N) and settling 0.32 s later; on E4 both forms work.
TEST(PaperMsdVariantsTest, LiteralPsiFormNearlyLeavesTheFunnelOnE3) {
  const Outcome rate = RunScenario("e3_sappc", {"controller.psi_form=rate"});
  const Outcome literal = RunScenario("e3_sappc", {"controller.psi_form=literal"});
  ASSERT_EQ(rate.metrics.status, RunStatus::kOk);
  ASSERT_EQ(literal.metrics.status, RunStatus::kOk);
  EXPECT_LT(rate.metrics.max_e_over_P, 0.5);
  EXPECT_GT(literal.metrics.max_e_over_P, 0.95);
  EXPECT_GT(literal.metrics.peak_abs_v, 1e6);
  EXPECT_LT(rate.metrics.peak_abs_v, 1e3);
  EXPECT_GT(*literal.metrics.settling_time, *rate.metrics.settling_time + 0.2);
  const Outcome e4 = RunScenario("e4_sappc", {"controller.psi_form=literal"});
  EXPECT_EQ(e4.metrics.status, RunStatus::kOk);
  EXPECT_LT(e4.metrics.max_e_over_P, 0.2);
}

// Table I (no compensator ξ, law (11)) on the saturated MSD: from E3's large initial error
// both controllers leave the funnel (sappc at 0.67 s); from E4 they do not.
TEST(PaperMsdVariantsTest, WithoutSaturationHandlingE3LeavesTheFunnel) {
  for (const char* scenario : {"e3_sappc", "e3_gppc"}) {
    const Outcome o = RunScenario(scenario, {"controller.saturation=false"});
    EXPECT_EQ(o.metrics.status, RunStatus::kViolated) << scenario;
  }
  for (const char* scenario : {"e4_sappc", "e4_gppc"}) {
    EXPECT_EQ(RunScenario(scenario, {"controller.saturation=false"}).metrics.status, RunStatus::kOk) << scenario;
  }
}

}  // namespace
}  // namespace ppcbed

namespace ppcbed {
namespace {

// E3/E4, "a fixed δ small enough for the large initial error wastes convergence time; the
// proposed adapts": from E3's 1.2 m error the proposed settles into Ψ∞ first (0.753 s against
// 1.342 s with δ = 3); from E4's zero error both stay inside the band from t = 0, and the claim
// shows as tighter tracking (IAE 0.0039 against 0.0084 m·s) with δ rising to 18.4.
TEST(PaperMsdClaimsTest, ProposedConvergesFasterThanTheFixedDecayRate) {
  for (const char* engine : {"engine=mujoco", "engine=ode"}) {
    const RunMetrics e3_proposed = RunScenario("e3_sappc", {engine}).metrics;
    const RunMetrics e3_fixed = RunScenario("e3_gppc", {engine}).metrics;
    ASSERT_TRUE(e3_proposed.settling_time && e3_fixed.settling_time);
    EXPECT_LT(*e3_proposed.settling_time, *e3_fixed.settling_time - 0.5) << engine;
    const RunMetrics e4_proposed = RunScenario("e4_sappc", {engine}).metrics;
    const RunMetrics e4_fixed = RunScenario("e4_gppc", {engine}).metrics;
    EXPECT_EQ(*e4_proposed.settling_time, 0.0) << engine;
    EXPECT_EQ(*e4_fixed.settling_time, 0.0) << engine;
    EXPECT_LT(e4_proposed.iae, 0.6 * e4_fixed.iae) << engine;
  }
}

}  // namespace
}  // namespace ppcbed
