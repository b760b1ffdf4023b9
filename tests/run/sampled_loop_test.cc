// The stepper (loop/sampled_loop.h) on shipped scenarios: an episode stepped to its end is the
// run `Simulate` gives, bit for bit, and a command from outside drives the plant and the trace.
#include "loop/sampled_loop.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "captured_run.h"
#include "loop/continuous_loop.h"
#include "loop/controller_failure.h"
#include "run/summary_json.h"
#include "test_support.h"
#include "trace_capture.h"

namespace ppcbed {
namespace {

using testing::SourcePath;
using testing::TraceCapture;

// Row by row, every column compared as bits (NaN and ±0 included).
void ExpectSameBits(const TraceCapture& a, const TraceCapture& b) {
  ASSERT_EQ(a.columns, b.columns);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t r = 0; r < a.rows.size(); ++r) {
    ASSERT_EQ(a.rows[r].size(), b.rows[r].size());
    ASSERT_EQ(0, std::memcmp(a.rows[r].data(), b.rows[r].data(), a.rows[r].size() * sizeof(double)))
        << "row " << r << " differs";
  }
}

class SteppedScenarioTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SteppedScenarioTest, SteppingToTheEndIsTheSimulatedRun) {
  const std::string file = SourcePath(GetParam());
  PreparedRun simulated = PrepareRun(file, {});
  TraceCapture simulated_trace;
  const RunMetrics expected = Simulate(*simulated.plant, *simulated.controller, simulated.options, &simulated_trace);

  PreparedRun stepped = PrepareRun(file, {});
  TraceCapture stepped_trace;
  SampledLoop loop(*stepped.plant, *stepped.controller, stepped.options, &stepped_trace);
  long steps = 0;
  while (!loop.done()) {
    ASSERT_EQ(loop.update(), steps);
    ASSERT_EQ(loop.time(), static_cast<double>(steps) * loop.period());  // t_k = k·T, never accumulated
    loop.Step();
    ++steps;
  }
  EXPECT_FALSE(loop.Step());
  const RunMetrics metrics = loop.Finish();

  ExpectSameBits(simulated_trace, stepped_trace);
  EXPECT_EQ(SummaryJson(simulated, expected, 0, nullptr), SummaryJson(stepped, metrics, 0, nullptr));
  EXPECT_EQ(metrics.outside_commands, 0);
  EXPECT_GT(steps, 0);
}

// The paper's MuJoCo run, the sensor and actuator stressors (noise, delay, quantisation, a
// rate limit), a run that fails early, and the reference ODE engine.
INSTANTIATE_TEST_SUITE_P(Shipped, SteppedScenarioTest,
                         ::testing::Values("scenarios/paper/e3_sappc.yaml", "scenarios/stressors/msd_sensors_sappc.yaml",
                                           "scenarios/stressors/msd_actuator_gppc.yaml",
                                           "scenarios/paper/e2_gppc.yaml", "scenarios/paper/e1_sappc.yaml"));

TEST(SampledLoopTest, AnOutsideCommandDrivesThePlantAndIsTraced) {
  PreparedRun run = PrepareRun(SourcePath("scenarios/paper/e3_sappc.yaml"), {"duration=0.05"});
  TraceCapture trace;
  SampledLoop loop(*run.plant, *run.controller, run.options, &trace);
  ASSERT_TRUE(loop.Step());  // the controller's own command first
  const double own = loop.output().v;
  const double outside = 3.25;
  ASSERT_TRUE(loop.Step(outside));
  EXPECT_NE(loop.output().v, outside);  // the controller was evaluated, its command not applied
  const int v = trace.Column("v"), u = trace.Column("u");
  ASSERT_EQ(trace.rows.size(), 2u);
  EXPECT_EQ(trace.rows[0][v], own);
  EXPECT_EQ(trace.rows[1][v], outside);
  EXPECT_EQ(trace.rows[1][u], outside);  // inside ū = 20 N: applied as commanded
  EXPECT_EQ(run.plant->applied_input(), outside);
  EXPECT_EQ(loop.outside_commands(), 1);
  EXPECT_THROW(loop.Step(NAN), std::invalid_argument);
  while (loop.Step(-100.0)) {
  }
  const RunMetrics m = loop.Finish();
  EXPECT_EQ(m.outside_commands, m.control_updates - 1);
  EXPECT_EQ(m.peak_abs_u, 20.0);  // −100 N saturated at ū
  EXPECT_NE(SummaryJson(run, m, 0, nullptr).find("\"outside_commands\""), std::string::npos);
  EXPECT_THROW(loop.Finish(), std::logic_error);
}

// Episodes one after another through one sink: each Reset sends the columns again, then rows.
TEST(SampledLoopTest, ResetStartsTheEpisodeAgainAndASeedChangesTheNoise) {
  PreparedRun run = PrepareRun(SourcePath("scenarios/stressors/msd_sensors_sappc.yaml"), {"duration=0.2"});
  TraceCapture trace;
  SampledLoop loop(*run.plant, *run.controller, run.options, &trace);
  auto episode = [&] {
    const size_t begin = trace.rows.size();
    while (loop.Step()) {
    }
    const std::string summary = SummaryJson(run, loop.Finish(), 0, nullptr);
    return std::make_pair(std::vector<std::vector<double>>(trace.rows.begin() + begin, trace.rows.end()), summary);
  };
  const auto first = episode();
  loop.Reset();
  const auto again = episode();
  loop.Reset(run.options.sensors.seed + 1);
  const auto reseeded = episode();
  EXPECT_EQ(first, again);
  ASSERT_EQ(reseeded.first.size(), first.first.size());
  const int measured = trace.Column("x2_measured");
  EXPECT_NE(reseeded.first[1][measured], first.first[1][measured]);
}

// What a caller reads between steps is what the next update sees: the measurement through the
// sensors (traced as x_measured in the row of that update), y_d at time().
TEST(SampledLoopTest, TheMeasuredStateBetweenStepsIsWhatTheNextUpdateSees) {
  PreparedRun run = PrepareRun(SourcePath("scenarios/stressors/msd_sensors_sappc.yaml"), {"duration=0.05"});
  TraceCapture trace;
  SampledLoop loop(*run.plant, *run.controller, run.options, &trace);
  std::vector<Eigen::VectorXd> seen;
  std::vector<double> references;
  while (!loop.done()) {
    seen.push_back(loop.measured_state());
    references.push_back(loop.reference().value[0]);
    loop.Step();
  }
  ASSERT_EQ(seen.size(), trace.rows.size());
  const int x1 = trace.Column("x1_measured"), x2 = trace.Column("x2_measured"), yd = trace.Column("yd");
  for (size_t k = 0; k < seen.size(); ++k) {
    ASSERT_EQ(seen[k][0], trace.rows[k][x1]) << k;
    ASSERT_EQ(seen[k][1], trace.rows[k][x2]) << k;
    ASSERT_EQ(references[k], trace.rows[k][yd]) << k;
  }
}

// A controller that cannot command at t = 0.02 s: the run ends there as controller_error, with
// the rows before it traced and the reason kept.
class FailingController : public Controller {
 public:
  std::string name() const override { return "failing"; }
  Eigen::VectorXd InitialState(const ControlContext&) const override { return {}; }
  void Evaluate(const ControlContext& context, const Eigen::VectorXd&, ControlOutput* output) const override {
    if (context.t >= 0.02 - 1e-12) throw ControllerFailure("no command at t = 0.02 s");
    output->v = 1.0;
  }
};

TEST(SampledLoopTest, AControllerFailureEndsTheRunAndKeepsItsRows) {
  PreparedRun run = PrepareRun(SourcePath("scenarios/paper/e3_sappc.yaml"), {"duration=0.1"},
                               std::make_unique<FailingController>());
  EXPECT_EQ(run.controller_name, "failing");
  EXPECT_NE(run.resolved_yaml.find("name: failing"), std::string::npos);
  EXPECT_EQ(run.resolved_yaml.find("rho1"), std::string::npos) << "the file's controller section was not left out";
  TraceCapture trace;
  SampledLoop loop(*run.plant, *run.controller, run.options, &trace);
  loop.StepToEnd();
  EXPECT_EQ(loop.status(), RunStatus::kControllerError);
  const RunMetrics m = loop.Finish();
  EXPECT_EQ(m.status, RunStatus::kControllerError);
  EXPECT_EQ(std::string(ToString(m.status)), "controller_error");
  EXPECT_EQ(m.reason, "no command at t = 0.02 s");
  EXPECT_EQ(trace.rows.size(), 20u);
  ASSERT_TRUE(m.failure_time.has_value());
  EXPECT_DOUBLE_EQ(*m.failure_time, 0.02);
}

// The continuous-time loop stepped by hand, one output period at a time, is the run
// SimulatePrepared gives for ode.continuous (CVODE here, the paper's E1 and an n = 3 plant).
TEST(ContinuousLoopTest, SteppingByHandIsTheContinuousRun) {
  for (const char* file : {"scenarios/paper/e1_sappc.yaml", "scenarios/higher_order/chain3_funnel.yaml"}) {
    const std::vector<std::string> sets = {"ode.continuous=true", "ode.integrator=cvode", "duration=1"};
    PreparedRun whole = PrepareRun(SourcePath(file), sets);
    TraceCapture whole_trace;
    const RunMetrics expected = SimulatePrepared(whole, &whole_trace);

    PreparedRun stepped = PrepareRun(SourcePath(file), sets);
    ContinuousOptions integration;
    integration.integrator = "cvode";
    integration.abs_tol = stepped.scenario.ode->abs_tol;
    integration.rel_tol = stepped.scenario.ode->rel_tol;
    TraceCapture stepped_trace;
    ContinuousLoop loop(*stepped.ode_plant, *stepped.controller, stepped.options, integration, &stepped_trace);
    long steps = 0;
    while (!loop.done()) {
      ASSERT_EQ(loop.time(), static_cast<double>(steps) * loop.period());
      loop.Step();
      ++steps;
    }
    EXPECT_EQ(steps, loop.updates()) << file;
    ExpectSameBits(whole_trace, stepped_trace);
    EXPECT_EQ(SummaryJson(whole, expected, 0, nullptr), SummaryJson(stepped, loop.Finish(), 0, nullptr)) << file;
  }
}

}  // namespace
}  // namespace ppcbed
