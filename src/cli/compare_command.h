// `ppcbed compare A.yaml B.yaml --out DIR [--video]`: runs the scenarios side by side (one
// thread each) into DIR/<stem>/, prints and writes DIR/compare.md, plots each run, and with
// --video renders DIR/video.mp4: both scenes and both funnels on one time axis.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ppcbed {

struct VideoFlags {
  bool video = false;
  std::string size;  // --video-size WxH ("" keeps the scenario's video.width/height)
  double fps = 0;    // --fps (0 keeps the scenario's video.fps)
};

// The --set overrides that --video-size and --fps stand for. Throws ConfigError for a size
// that is not WxH.
std::vector<std::string> VideoOverrides(const VideoFlags& flags);

struct CompareOptions {
  std::vector<std::string> scenarios;  // 2 or 3
  std::vector<std::string> sets;       // applied to every scenario
  std::string out_dir;
  bool force = false;
  VideoFlags video;
  const std::atomic<bool>* stop = nullptr;
};

// Exit code: 0 when every run ended ok, else the code of the first that did not (3, 4, 130).
int RunCompare(const CompareOptions& options);

// Progress of a render on stderr (a bar, on a terminal only, for renders over a second).
std::function<void(long, long)> RenderProgress();

}  // namespace ppcbed
