// --video, --video-size and --fps, shared by `run` and `compare`, and the render's progress bar.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ppcbed {

struct VideoFlags {
  bool video = false;
  std::string size;  // --video-size WxH ("" keeps the scenario's video.width/height)
  std::optional<double> fps;  // --fps (absent keeps the scenario's video.fps)
};

// Adds the three flags to `command`; `help` describes --video.
void AddVideoFlags(CLI::App* command, VideoFlags* flags, const char* help);

// The --set overrides that --video-size and --fps stand for. Throws ConfigError for a size
// that is not WxH.
std::vector<std::string> VideoOverrides(const VideoFlags& flags);

// Progress of a render on stderr (a bar, on a terminal only, for renders over a second).
std::function<void(long, long)> RenderProgress();

}  // namespace ppcbed
