// The recorder draws frame i from the trace rows up to t_i = i/fps, however fast the rows
// arrive: a feed filled before recording and one filled slowly while recording give the same
// bytes. Frames stop where the run ended (plus the one-second hold).
#include "render/video_recorder.h"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <filesystem>
#include <thread>

#include "plant/mujoco_handles.h"
#include "test_support.h"

namespace ppcbed {
namespace {

namespace fs = std::filesystem;
using testing::Slurp;
using testing::SourcePath;
using testing::TempOut;

// t, x1, x2, yd, e, v, u, P, delta: the columns of a sappc-like run, by role.
OutputLayout Columns() {
  OutputLayout c;
  c.Add(OutputRole::kTime, "s");
  c.AddState("m");
  c.AddState("m/s");
  for (OutputRole role : {OutputRole::kReference, OutputRole::kError, OutputRole::kCommand, OutputRole::kApplied,
                          OutputRole::kFunnel, OutputRole::kDecayRate}) {
    c.Add(role, "-");
  }
  return c;
}
const OutputLayout kColumns = Columns();

void Feed(TraceFeed* feed, double until, bool slowly) {
  feed->Begin(kColumns);
  for (int k = 0;; ++k) {
    const double t = k * 0.002;
    if (t > until + 1e-12) break;
    const double x1 = 0.5 * std::cos(3 * t), yd = -0.2;
    feed->Row({t, x1, -1.5 * std::sin(3 * t), yd, x1 - yd, 25 * std::sin(t), std::clamp(25 * std::sin(t), -20.0, 20.0),
               k == 0 ? INFINITY : 0.1 + 2 * std::exp(-t), 1 + t});
    if (slowly && k % 25 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  std::string note;
  if (until < 1.0) note.append("violated at t = ").append(std::to_string(until)).append(" s");
  feed->Close(note);
}

VideoColumn Column(const mjModel* model) {
  VideoColumn c;
  c.model = model;
  c.model_label = "msd.xml";
  c.duration = 1.0;
  c.input_limit = 20;
  c.caption = "test";
  c.has_funnel = c.has_delta = true;
  return c;
}

class VideoRecorderTest : public ::testing::Test {
 protected:
  ModelPtr model_ = LoadModelFromFile(SourcePath("models/msd.xml"));
  VideoScenario video_ = [] {
    VideoScenario v;
    v.width = 320;
    v.height = 180;
    v.fps = 20;
    return v;
  }();
  fs::path dir_ = [] {
    const fs::path d = TempOut("recorder");
    fs::create_directories(d);
    return d;
  }();
  void TearDown() override { fs::remove_all(dir_); }
};

TEST_F(VideoRecorderTest, SameVideoHoweverFastTheRowsArrive) {
  std::string bytes[2];
  for (int slow = 0; slow < 2; ++slow) {
    const std::string path = (dir_ / (slow ? "slow.mp4" : "fast.mp4")).string();
    VideoRecorder recorder({Column(model_.get())}, video_, path);
    TraceFeed feed;
    std::thread producer;
    if (slow) {
      producer = std::thread([&] { Feed(&feed, 1.0, true); });
    } else {
      Feed(&feed, 1.0, false);
    }
    const VideoResult result = recorder.Record({&feed}, nullptr, nullptr);
    if (producer.joinable()) producer.join();
    EXPECT_EQ(result.frames, 21);  // t = 0, 0.05, ..., 1.0
    EXPECT_TRUE(result.complete);
    bytes[slow] = Slurp(path);
  }
  ASSERT_FALSE(bytes[0].empty());
  EXPECT_TRUE(bytes[0] == bytes[1]) << "the video depends on the simulation's speed";
}

TEST_F(VideoRecorderTest, EndsOneSecondAfterARunThatEndedEarly) {
  const std::string path = (dir_ / "early.mp4").string();
  VideoColumn column = Column(model_.get());
  column.duration = 5.0;
  VideoRecorder recorder({column}, video_, path);
  EXPECT_EQ(recorder.planned_frames(), 101);
  TraceFeed feed;
  Feed(&feed, 0.5, false);  // ended at 0.5 s of 5 s
  const VideoResult result = recorder.Record({&feed}, nullptr, nullptr);
  EXPECT_EQ(result.frames, 31);  // 0 .. 1.5 s at 20 fps
  EXPECT_TRUE(result.complete);
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_COUNT), 31);
}

TEST_F(VideoRecorderTest, StopRequestFinishesAPlayableFile) {
  const std::string path = (dir_ / "stopped.mp4").string();
  VideoRecorder recorder({Column(model_.get())}, video_, path);
  TraceFeed feed;
  feed.Begin(kColumns);
  feed.Row({0, 0.5, 0, -0.2, 0.7, 1, 1, INFINITY, 1});  // one row, then nothing: the run hangs
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop = true;
  });
  const VideoResult result = recorder.Record({&feed}, &stop, nullptr);
  stopper.join();
  EXPECT_TRUE(result.interrupted);
  EXPECT_FALSE(result.complete);
  EXPECT_EQ(result.frames, 1);
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  cv::Mat frame;
  EXPECT_TRUE(capture.read(frame));
}

}  // namespace
}  // namespace ppcbed
