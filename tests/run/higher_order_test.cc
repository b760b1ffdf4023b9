// The shipped plants of order 3 and 4 with nonlinear regressors (scenarios/higher_order/),
// through the same path as `ppcbed run`, on the reference ODE engine:
//   Theorem 1 (no saturation, d = 0): |e| < p, the PIF, at every control update;
//   Theorem 3 (saturated): |e| < P, |u| ≤ ū, ‖θ̂‖ ≤ θM and bounded signals, |e| < Ψ∞ at the end;
// each from several initial states, and the measured places where they stop holding.
#include <gtest/gtest.h>

#include <cmath>

#include "captured_run.h"
#include "run/prepared_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::SourcePath;

using Outcome = testing::CapturedRun;

Outcome RunScenario(const std::string& scenario, std::vector<std::string> sets) {
  return testing::RunCaptured(SourcePath("scenarios/higher_order/" + scenario + ".yaml"), sets);
}

double ThetaHatNorm(const testing::TraceCapture& t, const std::vector<double>& row) {
  double sum = 0;
  for (int j = 1; j <= 3; ++j) sum += std::pow(row[t.Column("theta_hat_" + std::to_string(j))], 2);
  return std::sqrt(sum);
}

struct Start {
  std::string scenario;
  double x1;
};
std::string Name(const Start& s) {
  std::string x = FormatDouble(s.x1);
  std::replace(x.begin(), x.end(), '-', 'm');
  std::replace(x.begin(), x.end(), '.', 'p');
  return s.scenario + "_x1_" + x;
}

class Theorem1HigherOrderTest : public ::testing::TestWithParam<Start> {};

TEST_P(Theorem1HigherOrderTest, ErrorStaysInsideThePerformanceIndexFunction) {
  const Start& s = GetParam();
  const Outcome o = RunScenario(s.scenario, {"initial.x1=" + FormatDouble(s.x1), "controller.saturation=false",
                                             "ode.input_limit=.inf"});
  ASSERT_EQ(o.metrics.status, RunStatus::kOk) << o.metrics.reason;
  const testing::TraceCapture& t = o.trace;
  const int e = t.Column("e"), p = t.Column("p");
  double worst = 0;
  for (const auto& row : t.rows) {
    if (!std::isfinite(row[p])) continue;  // t = 0: Ψ = 1, p = ∞
    ASSERT_LT(std::abs(row[e]), row[p]) << "t = " << row[0];
    worst = std::max(worst, std::abs(row[e]) / row[p]);
  }
  EXPECT_GT(worst, 0.1) << "the bound is approached, not vacuous";
}

INSTANTIATE_TEST_SUITE_P(Shipped, Theorem1HigherOrderTest,
                         ::testing::Values(Start{"pendulum_lag_sappc", -1.5}, Start{"pendulum_lag_sappc", -0.5},
                                           Start{"pendulum_lag_sappc", 0.8}, Start{"pendulum_lag_sappc", 2.0},
                                           Start{"flexible_joint_sappc", -0.8}, Start{"flexible_joint_sappc", 0.0},
                                           Start{"flexible_joint_sappc", 0.6}, Start{"flexible_joint_sappc", 1.2}),
                         [](const auto& test_info) { return Name(test_info.param); });

class Theorem3HigherOrderTest : public ::testing::TestWithParam<Start> {};

TEST_P(Theorem3HigherOrderTest, SaturatedLoopKeepsItsFunnelWithBoundedSignals) {
  const Start& s = GetParam();
  PreparedRun run = PrepareRun(SourcePath("scenarios/higher_order/" + s.scenario + ".yaml"),
                               {"initial.x1=" + FormatDouble(s.x1)});
  const double u_max = run.plant->input_limit();
  const Outcome o = RunScenario(s.scenario, {"initial.x1=" + FormatDouble(s.x1)});
  ASSERT_EQ(o.metrics.status, RunStatus::kOk) << o.metrics.reason;
  EXPECT_LT(o.metrics.max_e_over_P, 1.0);
  EXPECT_LT(o.metrics.final_abs_e, run.scenario.settling_band) << "|e| < Ψ∞ at the end";
  EXPECT_LT(o.metrics.peak_abs_v, 1e3) << "bounded command";
  const testing::TraceCapture& t = o.trace;
  const int u = t.Column("u"), xi = t.Column("xi");
  for (const auto& row : t.rows) {
    ASSERT_LE(std::abs(row[u]), u_max) << "t = " << row[0];
    ASSERT_LE(ThetaHatNorm(t, row), s.scenario.rfind("pendulum", 0) == 0 ? 25.0 : 60.0) << "t = " << row[0];
    ASSERT_LT(std::abs(row[xi]), 1e3) << "bounded compensator at t = " << row[0];
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, Theorem3HigherOrderTest,
                         ::testing::Values(Start{"pendulum_lag_sappc", -1.5}, Start{"pendulum_lag_sappc", -0.5},
                                           Start{"pendulum_lag_sappc", 0.8}, Start{"pendulum_lag_gppc", -0.5},
                                           Start{"pendulum_lag_gppc", 0.8}, Start{"flexible_joint_sappc", -0.8},
                                           Start{"flexible_joint_sappc", 0.0}, Start{"flexible_joint_sappc", 0.6},
                                           Start{"flexible_joint_sappc", 1.2}, Start{"flexible_joint_gppc", 0.0},
                                           Start{"flexible_joint_gppc", 0.6}),
                         [](const auto& test_info) { return Name(test_info.param); });

// Where Theorem 3 does not hold here, measured: the saturation decides. The baseline's
// constant δ leaves the funnel from starts the proposed law handles (the paper's E2 claim, on
// these plants), and from x1(0) = 2 rad the pendulum leaves it under either law (|u| ≤ 15
// cannot bring the error back in time; without saturation Theorem 1 holds from there).
TEST(Theorem3HigherOrderTest, WhereTheSaturatedLoopLeavesItsFunnel) {
  const std::vector<std::pair<Start, double>> leaves = {
      {{"pendulum_lag_gppc", -1.5}, 0.127}, {{"pendulum_lag_sappc", 2.0}, 0.6195},
      {{"pendulum_lag_gppc", 2.0}, 0.087},  {{"flexible_joint_gppc", -0.8}, 0.8762},
      {{"flexible_joint_gppc", 1.2}, 0.805}};
  for (const auto& [start, at] : leaves) {
    const Outcome o = RunScenario(start.scenario, {"initial.x1=" + FormatDouble(start.x1)});
    EXPECT_EQ(o.metrics.status, RunStatus::kViolated) << Name(start);
    EXPECT_NEAR(o.metrics.end_time, at, 0.01) << Name(start);
  }
}

// delta_ddot on the n = 3 pendulum (psi_form rate: β''' needs δ''): taking δ'' = 0 loses the
// funnel from x1(0) = −1.5 rad at 1.13 s, where the model's δ'' keeps it; from 0.8 rad both
// keep it and differ in the third digit of max |e|/P.
TEST(Theorem3HigherOrderTest, DeltaSecondDerivativeMattersAtOrderThree) {
  const Outcome model = RunScenario("pendulum_lag_sappc", {"initial.x1=-1.5"});
  const Outcome neglect = RunScenario("pendulum_lag_sappc", {"initial.x1=-1.5", "controller.delta_ddot=neglect"});
  EXPECT_EQ(model.metrics.status, RunStatus::kOk);
  EXPECT_EQ(neglect.metrics.status, RunStatus::kViolated);
  EXPECT_NEAR(neglect.metrics.end_time, 1.133, 0.01);
  const Outcome a = RunScenario("pendulum_lag_sappc", {});
  const Outcome b = RunScenario("pendulum_lag_sappc", {"controller.delta_ddot=neglect"});
  EXPECT_EQ(b.metrics.status, RunStatus::kOk);
  EXPECT_NEAR(a.metrics.max_e_over_P, 0.652, 0.001);
  EXPECT_NEAR(b.metrics.max_e_over_P, 0.648, 0.001);
}

}  // namespace
}  // namespace ppcbed
