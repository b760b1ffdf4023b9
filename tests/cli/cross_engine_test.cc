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

#include "prepared_run.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::SourcePath;

class ColumnSink final : public TraceSink {
 public:
  explicit ColumnSink(std::vector<std::string> wanted) : wanted_(std::move(wanted)), data(wanted_.size()) {}
  void Begin(const std::vector<std::string>& columns) override {
    for (const auto& w : wanted_) index_.push_back(static_cast<int>(std::find(columns.begin(), columns.end(), w) - columns.begin()));
  }
  void Row(const std::vector<double>& v) override {
    for (size_t i = 0; i < index_.size(); ++i) data[i].push_back(v[index_[i]]);
  }
  std::vector<std::string> wanted_;
  std::vector<int> index_;
  std::vector<std::vector<double>> data;
};

ColumnSink RunColumns(const std::string& scenario, const std::vector<std::string>& sets) {
  PreparedRun run = PrepareRun(SourcePath("scenarios/paper/" + scenario + ".yaml"), sets);
  ColumnSink sink({"x1", "u"});
  const RunMetrics m = SimulatePrepared(run, &sink);
  EXPECT_EQ(m.status, RunStatus::kOk) << scenario << ": " << m.reason;
  return sink;
}

double MaxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

class CrossEngineTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossEngineTest, MujocoAndReferenceOdeAgreeWithinMujocosErrorEstimate) {
  const std::string scenario = GetParam();
  const ColumnSink mujoco = RunColumns(scenario, {"duration=3"});
  const ColumnSink mujoco_half = RunColumns(scenario, {"duration=3", "physics.timestep=0.0005", "control_period=0.001"});
  const ColumnSink ode = RunColumns(scenario, {"duration=3", "engine=ode"});
  for (int c = 0; c < 2; ++c) {
    const double estimate = 2 * MaxAbsDifference(mujoco.data[c], mujoco_half.data[c]);
    const double between = MaxAbsDifference(mujoco.data[c], ode.data[c]);
    const double kappa = 25 * 0.001;
    EXPECT_LE(between, estimate * (1 + kappa)) << scenario << " " << mujoco.wanted_[c];
    EXPECT_GE(between, estimate * (1 - kappa)) << scenario << " " << mujoco.wanted_[c];
    RecordProperty("max_abs_delta_" + mujoco.wanted_[c], FormatDouble(between));
    RecordProperty("mujoco_error_estimate_" + mujoco.wanted_[c], FormatDouble(estimate));
  }
}

INSTANTIATE_TEST_SUITE_P(PaperMsd, CrossEngineTest, ::testing::Values("e3_sappc", "e3_gppc", "e4_sappc", "e4_gppc"));

}  // namespace
}  // namespace ppcbed
