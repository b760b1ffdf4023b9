#include "video_encoder.h"

#include <dlfcn.h>

#include "render_error.h"

namespace ppcbed {

namespace {

using OpenFunction = decltype(&ppcbed_open_h264_encoder);

// Loaded once and never unloaded (FFmpeg and OpenCV keep global state); a failed load is
// tried again on the next video.
OpenFunction LoadModule() {
  static const OpenFunction open = [] {
    void* module = dlopen(PPCBED_VIDEOIO_MODULE, RTLD_NOW | RTLD_LOCAL);
    if (module == nullptr) {
      throw RenderError(std::string("cannot load the video encoder module " PPCBED_VIDEOIO_MODULE ": ") + dlerror());
    }
    void* entry = dlsym(module, "ppcbed_open_h264_encoder");
    if (entry == nullptr) {
      throw RenderError("the video encoder module " PPCBED_VIDEOIO_MODULE " has no ppcbed_open_h264_encoder");
    }
    return reinterpret_cast<OpenFunction>(entry);
  }();
  return open;
}

}  // namespace

std::unique_ptr<VideoEncoder> OpenH264Encoder(const std::string& path, int width, int height, double fps) {
  return std::unique_ptr<VideoEncoder>(LoadModule()(path.c_str(), width, height, fps));
}

}  // namespace ppcbed
