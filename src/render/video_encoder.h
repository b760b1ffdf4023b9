// The H.264 encoder under Mp4Writer. It lives in its own module, libppcbed_videoio.so, because
// OpenCV's videoio brings about 240 shared libraries (FFmpeg, GDAL, GDCM …) whose loading and
// static initialisers took 0.27 s of every ppcbed process; only a run that makes a video pays
// for them now, on its first video.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace ppcbed {

class VideoEncoder {
 public:
  virtual ~VideoEncoder() = default;
  // One top-down BGR frame of the size the encoder was opened with.
  virtual void Write(const cv::Mat& bgr) = 0;
  // Flushes the encoder and closes the file.
  virtual void Close() = 0;
};

// An H.264 (fourcc avc1) MP4 encoder writing `path`, through OpenCV's FFmpeg back end; nullptr
// when the back end cannot open it. Loads the module on first use and throws RenderError,
// naming the module and the loader's reason, when it cannot.
std::unique_ptr<VideoEncoder> OpenH264Encoder(const std::string& path, int width, int height, double fps);

}  // namespace ppcbed

// The module's one entry point (what OpenH264Encoder looks up): a new encoder, or nullptr.
extern "C" ppcbed::VideoEncoder* ppcbed_open_h264_encoder(const char* path, int width, int height, double fps);
