#include "run/prepared_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include "base/config_error.h"
#include "run/run_folder.h"
#include "test_support.h"
#include "trace/trace_reader.h"

namespace ppcbed {
namespace {

using testing::SourcePath;
using testing::Slurp;
namespace fs = std::filesystem;
fs::path TempDir(const std::string& name) { return testing::TempOut("prepared_" + name); }

std::string PrepareError(const std::vector<std::string>& sets) {
  try {
    PrepareRun(SourcePath("scenarios/msd_pd.yaml"), sets);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

TEST(PreparedRunTest, SameScenarioTwiceGivesByteIdenticalTraces) {
  std::string traces[2];
  for (int i = 0; i < 2; ++i) {
    PreparedRun run = PrepareRun(SourcePath("scenarios/msd_pd.yaml"), {"duration=2"});
    const fs::path dir = TempDir("determinism" + std::to_string(i));
    PrepareOutputFolder(dir.string(), false);
    ExecuteRun(run, dir.string());
    traces[i] = Slurp(dir / "trace.csv");
  }
  EXPECT_GT(traces[0].size(), 10000u);
  EXPECT_EQ(traces[0], traces[1]);
}

// The MuJoCo MSD, and an n = 3 plant whose regressors are expressions (written back as text).
class ResolvedScenarioTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ResolvedScenarioTest, ReproducesTheRun) {
  PreparedRun run = PrepareRun(SourcePath(GetParam()), {"duration=1", "initial.x1=0.1"});
  const std::string name = std::to_string(std::hash<std::string>()(GetParam()));
  const fs::path a = TempDir("resolved_a" + name), b = TempDir("resolved_b" + name);
  PrepareOutputFolder(a.string(), false);
  ExecuteRun(run, a.string());
  PreparedRun again = PrepareRun((a / "scenario.resolved.yaml").string(), {});
  PrepareOutputFolder(b.string(), false);
  ExecuteRun(again, b.string());
  EXPECT_EQ(Slurp(a / "trace.csv"), Slurp(b / "trace.csv"));
  EXPECT_EQ(Slurp(a / "scenario.resolved.yaml").substr(Slurp(a / "scenario.resolved.yaml").find('\n')),
            Slurp(b / "scenario.resolved.yaml").substr(Slurp(b / "scenario.resolved.yaml").find('\n')));
}

INSTANTIATE_TEST_SUITE_P(Shipped, ResolvedScenarioTest,
                         ::testing::Values("scenarios/msd_pd.yaml", "scenarios/higher_order/pendulum_lag_sappc.yaml"),
                         [](const auto& test_info) { return test_info.index == 0 ? std::string("Msd") : std::string("PendulumLag"); });

TEST(PreparedRunTest, ControlPeriodMustBeAWholeNumberOfSteps) {
  EXPECT_NE(PrepareError({"control_period=0.0015"}).find("control_period: must be a whole multiple of the physics timestep"),
            std::string::npos);
  PreparedRun run = PrepareRun(SourcePath("scenarios/msd_pd.yaml"), {"control_period=0.005", "physics.timestep=0.0005"});
  EXPECT_EQ(run.options.control_period, 0.005);
}

TEST(PreparedRunTest, ScenarioUMaxMustAgreeWithTheModel) {
  const std::string error = PrepareError({"plant.input_limit=25"});
  EXPECT_NE(error.find("plant.input_limit"), std::string::npos) << error;
  EXPECT_NE(error.find("20"), std::string::npos) << error;
  EXPECT_EQ(PrepareError({"plant.input_limit=20"}), "");
}

// h(v) = ū tanh(v/ū) is NaN for ū = ∞: refused at load, naming both keys, not a run that
// "diverges" at t = 0.
TEST(PreparedRunTest, SaturationOnAPlantWithoutInputLimitIsRefused) {
  const std::string e2 = SourcePath("scenarios/paper/e2_sappc.yaml");
  std::string message;
  try {
    PrepareRun(e2, {"ode.input_limit=.inf"});
  } catch (const ConfigError& error) {
    message = error.what();
  }
  EXPECT_NE(message.find("controller.saturation: is on"), std::string::npos) << message;
  EXPECT_NE(message.find("ode.input_limit is .inf"), std::string::npos) << message;
  EXPECT_NO_THROW(PrepareRun(e2, {"ode.input_limit=.inf", "controller.saturation=false"}));
}

// E2 from x1(0) = 5 m: under the literal reading δ(t) falls, the funnel reopens from 0.74 to
// 2·10⁴ with |e| following it to 3·10³ m — never "violated", so it used to end "ok". The rate
// reading's funnel only shrinks.
TEST(PreparedRunTest, AFunnelThatReopensWithoutBoundEndsUnbounded) {
  const std::string e2 = SourcePath("scenarios/paper/e2_sappc.yaml");
  PreparedRun literal = PrepareRun(e2, {"initial.x1=5", "controller.psi_form=literal"});
  const RunMetrics m = SimulatePrepared(literal, nullptr, nullptr);
  EXPECT_EQ(m.status, RunStatus::kUnbounded) << m.reason;
  EXPECT_EQ(m.failure_signal, "P");
  EXPECT_GT(m.funnel_reopening, 1e4);
  PreparedRun rate = PrepareRun(e2, {"initial.x1=5"});
  const RunMetrics r = SimulatePrepared(rate, nullptr, nullptr);
  EXPECT_EQ(r.status, RunStatus::kOk);
  EXPECT_EQ(r.funnel_reopening, 1.0);
}

// outputs.trace_every thins the trace of a long run, not its metrics: every update still counts.
TEST(PreparedRunTest, TraceEveryKeepsEveryNthRowAndTheSameMetrics) {
  const std::string e3 = SourcePath("scenarios/paper/e3_sappc.yaml");
  const fs::path all = TempDir("every1"), thin = TempDir("every7");
  PreparedRun a = PrepareRun(e3, {"duration=1"});
  PreparedRun b = PrepareRun(e3, {"duration=1", "outputs.trace_every=7"});
  PrepareOutputFolder(all.string(), false);
  PrepareOutputFolder(thin.string(), false);
  const RunReport ra = ExecuteRun(a, all.string());
  const RunReport rb = ExecuteRun(b, thin.string());
  EXPECT_EQ(ra.metrics.iae, rb.metrics.iae);
  EXPECT_EQ(ra.metrics.max_e_over_P, rb.metrics.max_e_over_P);
  EXPECT_EQ(rb.metrics.control_updates, 1000);
  const TraceTable full((all / "trace.csv").string()), sampled((thin / "trace.csv").string());
  ASSERT_EQ(full.rows(), 1000u);
  ASSERT_EQ(sampled.rows(), 143u);  // updates 0, 7, …, 994
  for (size_t k = 0; k < sampled.rows(); ++k) EXPECT_EQ(sampled.Column("e")[k], full.Column("e")[7 * k]);
}

TEST(PreparedRunTest, ModelAndBindingErrorsAreNamed) {
  EXPECT_NE(PrepareError({"model=/nonexistent.xml"}).find("/nonexistent.xml"), std::string::npos);
  EXPECT_NE(PrepareError({"plant.joint=hinge"}).find("no joint named 'hinge'"), std::string::npos);
  EXPECT_NE(PrepareError({"controller.kp=-3"}).find("controller.kp: must be a positive gain"), std::string::npos);
  EXPECT_NE(PrepareError({"controller.name=pdd"}).find("did you mean 'pid'"), std::string::npos);
  EXPECT_NE(PrepareError({"controller.kpp=3"}).find("did you mean 'controller.kp'"), std::string::npos);
}

TEST(PreparedRunTest, OutputFolderHoldingARunIsRefusedWithoutForce) {
  const fs::path dir = TempDir("refuse");
  PreparedRun run = PrepareRun(SourcePath("scenarios/msd_pd.yaml"), {"duration=0.1"});
  PrepareOutputFolder(dir.string(), false);
  ExecuteRun(run, dir.string());
  EXPECT_THROW(PrepareOutputFolder(dir.string(), false), std::runtime_error);
  EXPECT_NO_THROW(PrepareOutputFolder(dir.string(), true));
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
}

}  // namespace
}  // namespace ppcbed

namespace ppcbed {
namespace {

// --set controller.name=gppc on a sappc file leaves sappc's keys behind: the message says how
// to switch the whole section, and that way works.
TEST(PreparedRunTest, AControllerSwitchBySetSaysHowToSwitchTheSection) {
  const std::string file = testing::SourcePath("scenarios/paper/e3_sappc.yaml");
  try {
    PrepareRun(file, {"controller.name=gppc"});
    FAIL() << "sappc's rho1 was accepted for gppc";
  } catch (const ConfigError& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("controller.rho1: unknown key"), std::string::npos) << what;
    EXPECT_NE(what.find("--set switched controller.name to 'gppc'"), std::string::npos) << what;
    EXPECT_NE(what.find("--set 'controller={name: gppc, …}'"), std::string::npos) << what;
  }
  const PreparedRun run = PrepareRun(
      file, {"controller={name: gppc, c: [20, 25], gamma: 1, psi_inf: 0.01, lambda: 20, theta_max: 10, "
             "phi1: [[0, 0], [0, 0]], phi2: [[1, 0], [0, 1]], delta: 3}"});
  EXPECT_EQ(run.controller_name, "gppc");
  try {
    PrepareRun(file, {"controller.rho9=1"});  // not a switch: no hint
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_EQ(std::string(error.what()).find("switched"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace ppcbed
