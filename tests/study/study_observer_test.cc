// A sweep as a library call: its observer sees every run with its metrics and the progress, and
// stops it by its flag; the outcome says what was written.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>

#include "e2_sweep.h"
#include "study/sweep/sweep.h"
#include "test_support.h"

namespace ppcbed {
namespace {

namespace fs = std::filesystem;
using testing::Slurp;

// One thread: the rows come in grid order, so a stop after the fifth run leaves five rows.
SweepOptions E2Sweep(const fs::path& out) {
  SweepOptions o = testing::E2Sweep(out);
  o.threads = 1;
  return o;
}

class CountingObserver final : public StudyObserver {
 public:
  explicit CountingObserver(long stop_after = -1) : stop_after_(stop_after) {}
  const std::atomic<bool>* stop() const override { return &flag_; }
  void RunFinished(const std::string& out_dir, long index, const std::string& controller, const RunMetrics& m) override {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_FALSE(out_dir.empty());
    indices.insert(index);
    controllers.insert(controller);
    if (m.status == RunStatus::kOk) ++ok;
    if (static_cast<long>(indices.size()) == stop_after_) flag_ = true;
  }
  void Progress(const std::string& unit, long done, long total) override {
    EXPECT_EQ(unit, "runs");
    EXPECT_LE(done, total);
    last_done = done;
    last_total = total;
  }
  void ProgressEnd() override { ended = true; }

  std::set<long> indices;
  std::set<std::string> controllers;
  long ok = 0, last_done = -1, last_total = -1;
  bool ended = false;

 private:
  long stop_after_;
  std::atomic<bool> flag_{false};
  std::mutex mutex_;
};

TEST(SweepStudyTest, TheObserverSeesEveryRunAndTheProgress) {
  const fs::path out = testing::TempOut("study_all");
  CountingObserver observer;
  const SweepOutcome r = RunSweep(E2Sweep(out), &observer);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.written, 18);
  EXPECT_EQ(r.previous_rows, 0);
  EXPECT_EQ(observer.indices.size(), 18u);
  EXPECT_EQ(*observer.indices.rbegin(), 17);
  EXPECT_EQ(observer.controllers, (std::set<std::string>{"sappc", "gppc"}));
  long rows = 0;
  for (const auto& [status, n] : r.counts) rows += n;
  EXPECT_EQ(rows, 18);
  EXPECT_EQ(r.counts.count("ok") ? r.counts.at("ok") : 0, observer.ok);
  EXPECT_EQ(observer.last_done, 18);
  EXPECT_EQ(observer.last_total, 18);
  EXPECT_TRUE(observer.ended);
  EXPECT_EQ(r.csv_path, (out / "sweep.csv").string());
  EXPECT_FALSE(r.heat_maps.empty());
  EXPECT_TRUE(fs::exists(r.manifest_path));
}

// Stopped by its flag after the fifth run (one thread: the fifth row is the last), then resumed
// without an observer: the same sweep.csv as one uninterrupted call.
TEST(SweepStudyTest, TheObserversFlagStopsItAndResumeCompletesIt) {
  const fs::path whole = testing::TempOut("study_whole"), stopped = testing::TempOut("study_stopped");
  ASSERT_TRUE(RunSweep(E2Sweep(whole)).complete);
  CountingObserver observer(5);
  const SweepOutcome first = RunSweep(E2Sweep(stopped), &observer);
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.written, 5);
  EXPECT_TRUE(first.heat_maps.empty());
  EXPECT_NE(Slurp(stopped / "sweep.json").find("\"status\": \"interrupted\""), std::string::npos);
  SweepOptions again = E2Sweep(stopped);
  again.resume = true;
  const SweepOutcome second = RunSweep(again);
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.previous_rows, 5);
  EXPECT_EQ(second.written, 13);
  EXPECT_EQ(Slurp(stopped / "sweep.csv"), Slurp(whole / "sweep.csv"));
}

}  // namespace
}  // namespace ppcbed
