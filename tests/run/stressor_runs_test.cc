// Stressors through the whole run path (scenario keys → PrepareRun → Simulate): seeded and
// bit-reproducible, invisible when absent, the controller fed the measurement while the trace
// and the metrics keep the truth, and every bad key refused at its line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <string>
#include <vector>

#include "base/config_error.h"
#include "captured_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::CapturedRun;
using testing::RunCaptured;
using testing::SourcePath;

const std::string kE3 = SourcePath("scenarios/paper/e3_sappc.yaml");

std::vector<std::string> With(std::vector<std::string> sets) {
  sets.push_back("duration=1");
  return sets;
}

TEST(StressorRunTest, SameSeedGivesTheSameTraceBitForBitAnotherSeedAnother) {
  const std::vector<std::string> noisy = {"sensors.noise_std.x1=0.0005", "sensors.noise_std.x2=0.01",
                                          "sensors.quantum.x1=0.0001"};
  std::vector<std::string> seed1 = noisy, seed2 = noisy;
  seed1.push_back("sensors.seed=11");
  seed2.push_back("sensors.seed=12");
  const CapturedRun a = RunCaptured(kE3, With(seed1));
  const CapturedRun b = RunCaptured(kE3, With(seed1));
  const CapturedRun c = RunCaptured(kE3, With(seed2));
  ASSERT_EQ(a.metrics.status, RunStatus::kOk) << a.metrics.reason;
  EXPECT_EQ(a.trace.rows, b.trace.rows);
  const std::vector<double> m1 = a.trace.Values("x1_measured"), other = c.trace.Values("x1_measured");
  int same = 0;
  for (size_t k = 0; k < m1.size(); ++k) same += m1[k] == other[k];
  EXPECT_LT(same, static_cast<int>(m1.size()) / 10) << "another seed, another noise sequence";
}

// Existing behaviour stays: stressor keys at their neutral values change nothing, to the bit.
TEST(StressorRunTest, NeutralStressorsLeaveTheRunAsItWas) {
  const CapturedRun plain = RunCaptured(kE3, With({}));
  const CapturedRun neutral = RunCaptured(
      kE3, With({"sensors.noise_std.x1=0", "sensors.quantum.x2=0", "sensors.delay=0", "actuator.delay=0",
                 "actuator.rate_limit=.inf", "actuator.effectiveness=1", "actuator.effectiveness_at=0.5"}));
  EXPECT_EQ(plain.trace.columns, neutral.trace.columns);
  EXPECT_EQ(plain.trace.rows, neutral.trace.rows);
  EXPECT_EQ(std::count(plain.trace.columns.begin(), plain.trace.columns.end(), "x1_measured"), 0);
}

// With a measurement delay of 2 periods, x1_measured is x1 two rows before; and the commands
// are, bit for bit, what the controller computes from the measured columns (replayed here
// with the loop's own state step), not from the true ones.
TEST(StressorRunTest, TheControllerSeesTheMeasurementTheTraceKeepsBoth) {
  PreparedRun run = PrepareRun(kE3, With({"sensors.delay=2"}));
  testing::TraceCapture trace;
  const RunMetrics metrics = Simulate(*run.plant, *run.controller, run.options, &trace);
  const std::vector<double> x1 = trace.Values("x1"), m1 = trace.Values("x1_measured");
  const std::vector<double> m2 = trace.Values("x2_measured"), v = trace.Values("v"), t = trace.Values("t");
  ASSERT_EQ(x1.size(), 1000u);
  EXPECT_EQ(m1[1], x1[0]) << "before the first sample arrives, the one taken at t = 0";
  for (size_t k = 2; k < x1.size(); ++k) ASSERT_EQ(m1[k], x1[k - 2]) << k;

  const Controller& controller = *run.controller;
  const Signal reference(run.options.reference);
  ControlContext context;
  context.input_limit = run.plant->input_limit();
  context.x = Eigen::Vector2d(m1[0], m2[0]);
  context.reference = reference.Sample(0.0);
  Eigen::VectorXd s = controller.InitialState(context);
  ControlOutput out = SizedOutput(controller);
  for (size_t k = 0; k < v.size(); ++k) {
    context.t = t[k];
    context.x = Eigen::Vector2d(m1[k], m2[k]);
    context.reference = reference.Sample(t[k]);
    controller.Evaluate(context, s, &out);
    ASSERT_EQ(out.v, v[k]) << "t = " << t[k];
    StepControllerState(out, run.options.control_period, &s);
    controller.ProjectState(&s);
  }
  // The metrics judge the true error: max |e|/P from x1, not from what the controller saw.
  const std::vector<double> yd = trace.Values("yd"), P = trace.Values("P");
  double true_max = 0;
  for (size_t k = 1; k < x1.size(); ++k) true_max = std::max(true_max, std::abs(x1[k] - yd[k]) / P[k]);
  EXPECT_DOUBLE_EQ(metrics.max_e_over_P, true_max);
}

// The delayed measurement lets the true error leave the funnel while the controller's measured
// one is inside: the run ends there, as violated, and says why.
TEST(StressorRunTest, TheTrueErrorLeavingTheFunnelEndsTheRun) {
  const CapturedRun run = RunCaptured(kE3, {"sensors.delay=5"});
  EXPECT_EQ(run.metrics.status, RunStatus::kViolated);
  EXPECT_NE(run.metrics.reason.find("true |e|"), std::string::npos) << run.metrics.reason;
}

// Measurement noise on x1 makes the controller's measured error leave its funnel while the true
// one is well inside: the run says it was the measured error, with its value, P and the true e.
TEST(StressorRunTest, AViolationOfTheMeasuredErrorSaysSo) {
  const CapturedRun run = RunCaptured(kE3, {"sensors.noise_std.x1=0.004"});
  const RunMetrics& m = run.metrics;
  ASSERT_EQ(m.status, RunStatus::kViolated);
  EXPECT_EQ(m.failure_signal, "e_measured");
  EXPECT_NE(m.reason.find("the measured |e| = "), std::string::npos) << m.reason;
  EXPECT_NE(m.reason.find("the true e was "), std::string::npos) << m.reason;
  // The last traced row is the update before; its P bounds the measured error that left it.
  const std::vector<double> P = run.trace.Values("P"), e = run.trace.Values("e");
  ASSERT_FALSE(P.empty());
  EXPECT_GT(std::abs(m.failure_value), 0.8 * P.back()) << "the measured error was not near P";
  EXPECT_LT(std::abs(e.back()), 0.5 * P.back()) << "the true error was near P: not the case this test is about";
  EXPECT_LT(m.max_e_over_P, 0.5);
}

TEST(StressorRunTest, TheActuatorDelayAppliesTheCommandDPeriodsLate) {
  const CapturedRun run = RunCaptured(kE3, With({"actuator.delay=3"}));
  const std::vector<double> v = run.trace.Values("v"), u = run.trace.Values("u");
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(u[k], 0.0) << k;
  for (size_t k = 3; k < v.size(); ++k) ASSERT_EQ(u[k], std::clamp(v[k - 3], -20.0, 20.0)) << k;
}

TEST(StressorRunTest, ParameterChangeRunsOnBothEngines) {
  const CapturedRun mujoco = RunCaptured(kE3, {"parameter_change.field=body_mass", "parameter_change.name=mass",
                                               "parameter_change.factor=1.2", "parameter_change.at=2"});
  EXPECT_EQ(mujoco.metrics.status, RunStatus::kOk) << mujoco.metrics.reason;
  const CapturedRun plain = RunCaptured(kE3, {});
  const std::vector<double> a = mujoco.trace.Values("x1"), b = plain.trace.Values("x1");
  EXPECT_EQ(std::vector<double>(a.begin(), a.begin() + 2000), std::vector<double>(b.begin(), b.begin() + 2000))
      << "identical before t = 2 s";
  EXPECT_GT(testing::MaxAbsDifference(a, b), 1e-6) << "and not after";
  const CapturedRun ode = RunCaptured(kE3, {"engine=ode", "parameter_change.field=theta", "parameter_change.index=1",
                                            "parameter_change.factor=1.2", "parameter_change.at=2"});
  EXPECT_EQ(ode.metrics.status, RunStatus::kOk) << ode.metrics.reason;
}

#ifdef PPCBED_EXECUTABLE  // runs the ppcbed binary: not built with PPCBED_WITH_CLI=OFF
// The file itself, as `ppcbed run` writes it: two runs with the same seed give the same bytes.
TEST(StressorRunTest, TraceFilesOfTheSameSeedAreByteIdentical) {
  const auto a = testing::TempOut("stressor_seed_a"), b = testing::TempOut("stressor_seed_b");
  const std::string args = SourcePath("scenarios/stressors/msd_sensors_sappc.yaml") + " --set duration=1 --out ";
  ASSERT_EQ(testing::RunPpcbed("run " + args + a.string()).code, 0);
  ASSERT_EQ(testing::RunPpcbed("run " + args + b.string()).code, 0);
  const std::string trace = testing::Slurp(a / "trace.csv");
  EXPECT_NE(trace.find("x1_measured"), std::string::npos);
  EXPECT_EQ(trace, testing::Slurp(b / "trace.csv"));
  const std::string resolved = testing::Slurp(a / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("seed: 1"), std::string::npos) << "the seed is recorded with the run";
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}
#endif  // PPCBED_EXECUTABLE

// The shipped stressor scenarios, as measured (max |e|/P): the MSD's sensors sappc 0.417,
// gppc 0.957; its actuator sappc 0.443, gppc 0.964; the pendulum's payload sappc 0.553,
// gppc 0.537. Every one keeps its funnel.
class StressorScenarioTest : public ::testing::TestWithParam<std::string> {};

TEST_P(StressorScenarioTest, KeepsItsFunnel) {
  const CapturedRun r = RunCaptured(SourcePath("scenarios/stressors/" + GetParam() + ".yaml"));
  EXPECT_EQ(r.metrics.status, RunStatus::kOk) << r.metrics.reason;
}

INSTANTIATE_TEST_SUITE_P(Shipped, StressorScenarioTest,
                         ::testing::Values("msd_sensors_sappc", "msd_sensors_gppc", "msd_actuator_sappc",
                                           "msd_actuator_gppc", "pendulum_payload_sappc", "pendulum_payload_gppc"));

std::string PrepareError(const std::vector<std::string>& sets) {
  try {
    PrepareRun(kE3, sets);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "accepted";
}

TEST(StressorRunTest, BadStressorsAreRefusedNamingTheKey) {
  EXPECT_NE(PrepareError({"sensors.noise_std.x3=0.1"}).find("sensors.noise_std.x3: the plant has order 2"),
            std::string::npos);
  EXPECT_NE(PrepareError({"sensors.noise_std.x1=-1"}).find("sensors.noise_std.x1: must be a finite number >= 0"),
            std::string::npos);
  EXPECT_NE(PrepareError({"actuator.effectiveness=1.5"}).find("actuator.effectiveness: must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(PrepareError({"parameter_change.field=body_mass", "parameter_change.name=payload"})
                .find("parameter_change.name: the model has no body named 'payload'"),
            std::string::npos);
  EXPECT_NE(PrepareError({"parameter_change.field=theta"}).find("parameter_change.field: 'theta' is not one of"),
            std::string::npos);
  EXPECT_NE(PrepareError({"engine=ode", "ode.continuous=true", "sensors.delay=1"})
                .find("sensors: acts at control updates; the continuous-time loop"),
            std::string::npos);
}

}  // namespace
}  // namespace ppcbed
