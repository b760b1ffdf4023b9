// The MP4 decodes back (OpenCV) to the frames, size and duration written; the codec is
// H.264 with 4:2:0 chroma; the file takes its name only when finished.
#include "render/mp4_writer.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>

#include "render/render_error.h"
#include "test_support.h"

namespace ppcbed {
namespace {

namespace fs = std::filesystem;
using testing::TempOut;

std::string FourCc(double code) {
  const int c = static_cast<int>(code);
  return {static_cast<char>(c & 255), static_cast<char>((c >> 8) & 255), static_cast<char>((c >> 16) & 255),
          static_cast<char>((c >> 24) & 255)};
}

TEST(Mp4WriterTest, DecodesToTheFramesWritten) {
  const fs::path dir = TempOut("mp4");
  fs::create_directories(dir);
  const std::string path = (dir / "clip.mp4").string();
  Mp4Writer writer(path, 320, 240, 30);
  for (int i = 0; i < 45; ++i) {
    cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::rectangle(frame, {5 * i, 100}, {5 * i + 40, 140}, cv::Scalar(200, 100, 30), cv::FILLED);
    writer.Write(frame);
  }
  EXPECT_FALSE(fs::exists(path)) << "an unfinished video must not carry its final name";
  EXPECT_EQ(writer.Finish(), 45);
  EXPECT_FALSE(fs::exists(Mp4Writer::PartialPath(path)));

  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(FourCc(capture.get(cv::CAP_PROP_FOURCC)), "avc1");  // H.264 in MP4
  EXPECT_EQ(FourCc(capture.get(cv::CAP_PROP_CODEC_PIXEL_FORMAT)), "I420");  // yuv420p
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_WIDTH), 320);
  EXPECT_EQ(capture.get(cv::CAP_PROP_FRAME_HEIGHT), 240);
  EXPECT_DOUBLE_EQ(capture.get(cv::CAP_PROP_FPS), 30);
  int decoded = 0;
  cv::Mat frame, last;
  while (capture.read(frame)) {
    last = frame.clone();
    ++decoded;
  }
  EXPECT_EQ(decoded, 45);
  // The last frame's square is where it was drawn (x = 220..260), through the lossy codec.
  ASSERT_FALSE(last.empty());
  const cv::Vec3b inside = last.at<cv::Vec3b>(120, 240), outside = last.at<cv::Vec3b>(120, 100);
  EXPECT_LT(inside[2], 150);
  EXPECT_GT(outside[2], 200);
  fs::remove_all(dir);
}

TEST(Mp4WriterTest, OddSizeIsRefusedNamingThePath) {
  try {
    Mp4Writer writer("/tmp/odd.mp4", 321, 240, 30);
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_NE(std::string(error.what()).find("/tmp/odd.mp4"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("321x240"), std::string::npos);
  }
}

TEST(Mp4WriterTest, AbandonedVideoKeepsItsPartialName) {
  const fs::path dir = TempOut("mp4_abandoned");
  fs::create_directories(dir);
  const std::string path = (dir / "clip.mp4").string();
  {
    Mp4Writer writer(path, 64, 64, 10);
    writer.Write(cv::Mat(64, 64, CV_8UC3, cv::Scalar(0, 0, 0)));
  }
  EXPECT_FALSE(fs::exists(path));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ppcbed
