// libppcbed_videoio.so: the only code that links OpenCV's videoio (see video_encoder.h).
#include <opencv2/videoio.hpp>

#include "render/video_encoder.h"

namespace {

class OpenCvEncoder final : public ppcbed::VideoEncoder {
 public:
  explicit OpenCvEncoder(std::unique_ptr<cv::VideoWriter> writer) : writer_(std::move(writer)) {}
  void Write(const cv::Mat& bgr) override { writer_->write(bgr); }
  void Close() override { writer_->release(); }

 private:
  std::unique_ptr<cv::VideoWriter> writer_;
};

}  // namespace

extern "C" ppcbed::VideoEncoder* ppcbed_open_h264_encoder(const char* path, int width, int height, double fps) {
  auto writer = std::make_unique<cv::VideoWriter>(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
                                                  fps, cv::Size(width, height));
  if (!writer->isOpened()) return nullptr;
  return new OpenCvEncoder(std::move(writer));
}
