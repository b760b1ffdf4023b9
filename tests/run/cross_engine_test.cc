// The MSD under the same controller and control period on both engines. MuJoCo's error is
// estimated by Richardson's argument from a run at half its physics step (control period kept
// at 1 ms): its leading error is first order, because MuJoCo holds the disturbance d(t) over
// each physics step while the reference engine integrates it continuously. So
// err(dt) = 2·|x(dt) − x(dt/2)|·(1 + O(ω·dt)), the correction bounded by κ = c2·dt = 0.025 for
// closed-loop dynamics no faster than the largest gain c2 = 25 1/s. The reference engine runs
// at tolerance 1e-10, negligible here. The check is two-sided: the engines differ by MuJoCo's
// estimated error, within κ, neither less (which would mean the estimate is wrong) nor more.
// Measured ratios |Δ|/estimate: 0.993 to 1.005.
#include <gtest/gtest.h>

#include <algorithm>

#include "captured_run.h"
#include "run/prepared_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::SourcePath;


testing::TraceCapture RunColumns(const std::string& scenario, const std::vector<std::string>& sets) {
  const std::string path = scenario.find('/') == std::string::npos ? "scenarios/paper/" + scenario : "scenarios/" + scenario;
  PreparedRun run = PrepareRun(SourcePath(path + ".yaml"), sets);
  testing::TraceCapture sink;
  const RunMetrics m = SimulatePrepared(run, &sink);
  EXPECT_EQ(m.status, RunStatus::kOk) << scenario << ": " << m.reason;
  return sink;
}

double MaxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  return testing::MaxAbsDifference(a, b);
}

class CrossEngineTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossEngineTest, MujocoAndReferenceOdeAgreeWithinMujocosErrorEstimate) {
  const std::string scenario = GetParam();
  const testing::TraceCapture mujoco = RunColumns(scenario, {"duration=3"});
  const testing::TraceCapture mujoco_half =
      RunColumns(scenario, {"duration=3", "physics.timestep=0.0005", "control_period=0.001"});
  const testing::TraceCapture ode = RunColumns(scenario, {"duration=3", "engine=ode"});
  for (const std::string column : {"x1", "u"}) {
    const double estimate = 2 * MaxAbsDifference(mujoco.Values(column), mujoco_half.Values(column));
    const double between = MaxAbsDifference(mujoco.Values(column), ode.Values(column));
    const double kappa = 25 * 0.001;
    EXPECT_LE(between, estimate * (1 + kappa)) << scenario << " " << column;
    EXPECT_GE(between, estimate * (1 - kappa)) << scenario << " " << column;
    RecordProperty("max_abs_delta_" + column, FormatDouble(between));
    RecordProperty("mujoco_error_estimate_" + column, FormatDouble(estimate));
  }
}

// The continuous-time loop with the two integrators, both at tolerance 1e-10: they agree to the
// accumulated tolerance (measured max |Δx1| 1.7e-9 m on E3, asserted < 1e-7 m: 1e3 times the
// local tolerance), so the continuous results do not depend on the integrator.
TEST(ContinuousLoopTest, DormandPrinceAndCvodeAgree) {
  for (const char* scenario : {"e3_sappc", "e3_gppc"}) {
    const std::vector<std::string> base = {"duration=2", "engine=ode", "ode.continuous=true"};
    std::vector<std::string> dopri = base, cvode = base;
    dopri.push_back("ode.integrator=dopri5");
    cvode.push_back("ode.integrator=cvode");
    const testing::TraceCapture a = RunColumns(scenario, dopri), b = RunColumns(scenario, cvode);
    EXPECT_LT(MaxAbsDifference(a.Values("x1"), b.Values("x1")), 1e-7) << scenario;
  }
}

// E2's baseline from x1(0) = 5.42 m: near the funnel's edge ξ and v grow to 1e9 and the loop
// turns stiff. Dormand–Prince stops and says so; CVODE reaches the violation, at the instant
// the sampled loop reports it (0.262 s).
TEST(ContinuousLoopTest, StiffEdgeNeedsCvode) {
  auto run = [](const std::string& integrator) {
    PreparedRun prepared = PrepareRun(SourcePath("scenarios/paper/e2_gppc.yaml"),
                                      {"initial.x1=5.42", "ode.continuous=true", "ode.integrator=" + integrator});
    return SimulatePrepared(prepared, nullptr);
  };
  const RunMetrics dopri = run("dopri5"), cvode = run("cvode");
  EXPECT_EQ(dopri.status, RunStatus::kDiverged);
  EXPECT_NE(dopri.reason.find("too stiff"), std::string::npos) << dopri.reason;
  EXPECT_EQ(cvode.status, RunStatus::kViolated);
  EXPECT_NEAR(*cvode.failure_time, 0.262, 0.001);
}

INSTANTIATE_TEST_SUITE_P(PaperMsd, CrossEngineTest, ::testing::Values("e3_sappc", "e3_gppc", "e4_sappc", "e4_gppc"));

// Without a disturbance (the pendulum, the MSD behind its first-order actuator) MuJoCo's RK4
// keeps its fourth order and its error is err(dt) = (16/15)·|x(dt) − x(dt/2)|·(1 + O(λ·dt));
// the reference engine runs at 1e-14 here, so that its own error is negligible. Checked
// two-sided within κ = 25·dt as above, for x1, x2, u, and x3 (msd_lag: the activation) and
// x4 (flexible_joint: the scaled rotor angle and rate).
// Measured ratios |Δ|/estimate at dt = 2 ms: 0.996 to 1.001 (at 1 ms the RK4 error, ~2e-13 rad
// on the pendulum, is within a few per cent of the rounding 3000 steps accumulate).
class UndisturbedCrossEngineTest : public ::testing::TestWithParam<std::string> {};

TEST_P(UndisturbedCrossEngineTest, MujocoAndReferenceOdeAgreeWithinRk4sErrorEstimate) {
  const std::string scenario = GetParam();
  // At 2 ms, so that the RK4 error (~3e-12 rad) stands well above the rounding that 1500 steps
  // accumulate (~1e-15).
  const std::vector<std::string> base = {"duration=3", "control_period=0.002"};
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.begin(), base.begin(), base.end());
    return more;
  };
  const testing::TraceCapture mujoco = RunColumns(scenario, with({"physics.timestep=0.002"}));
  const testing::TraceCapture mujoco_half = RunColumns(scenario, with({"physics.timestep=0.001"}));
  const testing::TraceCapture ode = RunColumns(scenario, with({"engine=ode", "ode.abs_tol=1e-14", "ode.rel_tol=1e-14"}));
  const double kappa = 25 * 0.002;
  std::vector<std::string> columns = {"x1", "x2", "u"};
  for (const char* more : {"x3", "x4"}) {
    if (std::find(mujoco.columns.begin(), mujoco.columns.end(), more) != mujoco.columns.end()) columns.push_back(more);
  }
  for (const std::string& column : columns) {
    const double estimate = 16.0 / 15.0 * MaxAbsDifference(mujoco.Values(column), mujoco_half.Values(column));
    const double between = MaxAbsDifference(mujoco.Values(column), ode.Values(column));
    EXPECT_LE(between, estimate * (1 + kappa)) << scenario << " " << column;
    EXPECT_GE(between, estimate * (1 - kappa)) << scenario << " " << column;
    RecordProperty("ratio_" + column, FormatDouble(between / estimate));
  }
}

// flexible_joint/track_sappc is not among them: at T = 2 ms its input flips between ±ū every
// few periods from t = 2.8 s (a limit cycle the 1 ms scenario does not have), so rounding
// decides the sign; FlexibleJointScenariosTest compares it at its own 1 ms.
INSTANTIATE_TEST_SUITE_P(Models, UndisturbedCrossEngineTest,
                         ::testing::Values("pendulum/swing_sappc", "pendulum/swing_gppc", "msd_lag/e3_sappc",
                                           "flexible_joint/track_gppc"),
                         [](const auto& test_info) {
                           std::string name = test_info.param;
                           std::replace(name.begin(), name.end(), '/', '_');
                           return name;
                         });

}  // namespace
}  // namespace ppcbed
