// H.264 MP4 (yuv420p, plays in browsers) through OpenCV's FFmpeg back end, fourcc avc1 (a
// module loaded with the first video: video_encoder.h), encoded on its own thread so that
// encoding overlaps rendering. The file is written as
// "<name>.partial.mp4" and takes its final name in Finish(): a crash never leaves a video
// that looks complete, and Finish() after an interrupt still leaves a playable file.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <opencv2/core.hpp>

namespace ppcbed {

class VideoEncoder;

class Mp4Writer {
 public:
  // Throws RenderError naming `path` when the size is odd or the encoder cannot open the file.
  Mp4Writer(std::string path, int width, int height, double fps);
  ~Mp4Writer();  // abandons an unfinished file (stays .partial.mp4)
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // Queues one top-down BGR frame of the writer's size (blocks while a few are pending).
  // Throws RenderError if the encoder thread failed.
  void Write(cv::Mat frame);
  // Encodes what is queued, closes the file and renames it into place. Returns the frames
  // written. Throws RenderError on failure.
  long Finish();

  const std::string& path() const { return path_; }
  static std::string PartialPath(const std::string& path);

 private:
  void Encode();
  void Stop();

  std::string path_, partial_;
  int width_, height_;
  std::unique_ptr<VideoEncoder> writer_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<cv::Mat> queue_;
  bool closing_ = false;
  long written_ = 0;
  std::exception_ptr failure_;
  std::thread encoder_;
};

}  // namespace ppcbed
