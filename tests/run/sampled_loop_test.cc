// The stepper (loop/sampled_loop.h) on shipped scenarios: an episode stepped to its end is the
// run `Simulate` gives, bit for bit, and a command from outside drives the plant and the trace.
#include "loop/sampled_loop.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "captured_run.h"
#include "loop/continuous_loop.h"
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
