#include "cli/video_flags.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <regex>

#include "base/config_error.h"
#include "cli/progress_bar.h"
#include "run/scenario_checks.h"

namespace ppcbed {

void AddVideoFlags(CLI::App* command, VideoFlags* flags, const char* help) {
  CLI::Option* on = command->add_flag("--video", flags->video, help);
  command->add_option("--video-size", flags->size, "video frame WIDTHxHEIGHT, even (default: video.width/height, 1280x720)")
      ->needs(on);
  command->add_option("--fps", flags->fps, "video frames per simulated second (default: video.fps, 30)")->needs(on);
}

std::vector<std::string> VideoOverrides(const VideoFlags& flags) {
  std::vector<std::string> sets;
  if (!flags.size.empty()) {
    static const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
    std::smatch match;
    if (!std::regex_match(flags.size, match, pattern)) {
      throw ConfigError("--video-size " + flags.size + ": expected WIDTHxHEIGHT, e.g. --video-size 1280x720");
    }
    sets.push_back("video.width=" + match[1].str());
    sets.push_back("video.height=" + match[2].str());
  }
  if (flags.fps) {  // checked here, so the error names the flag, not video.fps
    const std::string problem = check::FrameRate(*flags.fps);
    if (!problem.empty()) throw ConfigError("--fps " + FormatDouble(*flags.fps) + ": " + problem);
    sets.push_back("video.fps=" + FormatDouble(*flags.fps));
  }
  return sets;
}

std::function<void(long, long)> RenderProgress() {
  auto bar = std::make_shared<ProgressBar>("frames");
  return [bar](long done, long total) { bar->Update(done, total); };
}

}  // namespace ppcbed
