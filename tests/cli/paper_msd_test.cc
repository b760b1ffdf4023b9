// The paper's MSD experiments (E3, E4) on the MuJoCo model, through the same path as
// `ppcbed run`: what Theorem 3 and Theorem 2 claim, checked on every control update, and
// the measured failures of the variants the paper leaves open.
#include <gtest/gtest.h>

#include <cmath>

#include "prepared_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::SourcePath;

class RowSink final : public TraceSink {
 public:
  void Begin(const std::vector<std::string>& c) override { columns = c; }
  void Row(const std::vector<double>& v) override { rows.push_back(v); }
  int Column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    EXPECT_NE(it, columns.end()) << name;
    return static_cast<int>(it - columns.begin());
  }
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

struct Outcome {
  RunMetrics metrics;
  RowSink trace;
};

Outcome RunScenario(const std::string& scenario, const std::vector<std::string>& sets = {}) {
  PreparedRun run = PrepareRun(SourcePath("scenarios/paper/" + scenario + ".yaml"), sets);
  Outcome outcome;
  outcome.metrics = Simulate(*run.plant, *run.controller, run.options, &outcome.trace);
  return outcome;
}

class PaperMsdTest : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperMsdTest, Theorems2And3HoldOnTheMujocoModel) {
  const Outcome o = RunScenario(GetParam());
  const RunMetrics& m = o.metrics;
  ASSERT_EQ(m.status, RunStatus::kOk) << m.reason;
  EXPECT_LT(m.max_e_over_P, 1.0) << "the PF is never violated";
  EXPECT_LT(m.final_abs_e, 0.01) << "|e| inside Ψ∞ at the end";
  const RowSink& t = o.trace;
  const int u = t.Column("u"), delta = t.Column("delta"), th1 = t.Column("theta_hat_1"), th2 = t.Column("theta_hat_2");
  const bool adaptive = GetParam().find("sappc") != std::string::npos;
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

INSTANTIATE_TEST_SUITE_P(E3E4, PaperMsdTest, ::testing::Values("e3_sappc", "e3_gppc", "e4_sappc", "e4_gppc"));

// Measured, not assumed (docs/derivation.md §6): with Table II's nonlinear damping the
// gains grow like β⁴ and the discrete loop blows up, at 1 ms and at 0.1 ms control periods.
TEST(PaperMsdVariantsTest, NonlinearDampingDivergesAtPracticalControlRates) {
  for (const char* scenario : {"e3_sappc", "e4_sappc", "e3_gppc"}) {
    for (const char* period : {"0.001", "0.0001"}) {
      const Outcome o = RunScenario(scenario, {"controller.nonlinear_damping=true", std::string("physics.timestep=") + period,
                                               std::string("control_period=") + period});
      EXPECT_EQ(o.metrics.status, RunStatus::kDiverged) << scenario << " at " << period << " s";
      EXPECT_EQ(o.metrics.failure_signal, "v");
      EXPECT_LT(*o.metrics.failure_time, 1.0);
    }
  }
}

// The literal reading of (5), Ψ = (1 − Ψ∞)exp(−δ(t)·t) + Ψ∞, makes Ψ̇ carry δ̇·t: on E3
// (e(0) = 1.2 m, saturating) the command blows up near t = 0.63 s; from E4's zero initial
// error it works.
TEST(PaperMsdVariantsTest, LiteralPsiFormFailsOnE3AndWorksOnE4) {
  const Outcome e3 = RunScenario("e3_sappc", {"controller.psi_form=literal"});
  EXPECT_EQ(e3.metrics.status, RunStatus::kDiverged);
  EXPECT_NEAR(*e3.metrics.failure_time, 0.63, 0.05);
  const Outcome e4 = RunScenario("e4_sappc", {"controller.psi_form=literal"});
  EXPECT_EQ(e4.metrics.status, RunStatus::kOk);
  EXPECT_LT(e4.metrics.max_e_over_P, 1.0);
}

}  // namespace
}  // namespace ppcbed
