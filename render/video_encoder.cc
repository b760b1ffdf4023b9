#include "video_encoder.h"

#include "shared_library.h"

namespace ppcbed {

namespace {

using OpenFunction = decltype(&ppcbed_open_h264_encoder);

// Loaded once and never unloaded (FFmpeg and OpenCV keep global state); a failed load is
// tried again on the next video.
OpenFunction LoadModule() {
  static const OpenFunction open = [] {
    void* module = OpenSharedLibrary("the video encoder module", PPCBED_VIDEOIO_MODULE, RTLD_NOW | RTLD_LOCAL);
    return SharedLibrarySymbol<OpenFunction>(module, PPCBED_VIDEOIO_MODULE, "ppcbed_open_h264_encoder");
  }();
  return open;
}

}  // namespace

std::unique_ptr<VideoEncoder> OpenH264Encoder(const std::string& path, int width, int height, double fps) {
  return std::unique_ptr<VideoEncoder>(LoadModule()(path.c_str(), width, height, fps));
}

}  // namespace ppcbed
