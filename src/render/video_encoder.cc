#include "render/video_encoder.h"

#include <filesystem>

#include "render/render_error.h"
#include "render/shared_library.h"

namespace ppcbed {

namespace {

using OpenFunction = decltype(&ppcbed_open_h264_encoder);

// The module of the build tree, else the installed one.
const char* ModulePath() {
#if PPCBED_WITH_VIDEO
  std::error_code ignored;
  return std::filesystem::exists(PPCBED_VIDEOIO_MODULE, ignored) ? PPCBED_VIDEOIO_MODULE : PPCBED_VIDEOIO_INSTALLED;
#else
  throw RenderError("this ppcbed was built with PPCBED_WITH_VIDEO=OFF: it has no video encoder (rebuild with "
                    "-DPPCBED_WITH_VIDEO=ON)");
#endif
}

// Loaded once and never unloaded (FFmpeg and OpenCV keep global state); a failed load is
// tried again on the next video.
OpenFunction LoadModule() {
  static const OpenFunction open = [] {
    const char* path = ModulePath();
    void* module = OpenSharedLibrary("the video encoder module", path, RTLD_NOW | RTLD_LOCAL);
    return SharedLibrarySymbol<OpenFunction>(module, path, "ppcbed_open_h264_encoder");
  }();
  return open;
}

}  // namespace

std::unique_ptr<VideoEncoder> OpenH264Encoder(const std::string& path, int width, int height, double fps) {
  return std::unique_ptr<VideoEncoder>(LoadModule()(path.c_str(), width, height, fps));
}

}  // namespace ppcbed
