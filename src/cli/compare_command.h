// `ppcbed compare A.yaml B.yaml [C.yaml] --out DIR [--video]`: runs the scenarios side by side
// (one thread each) into DIR/<stem>/, prints and writes DIR/compare.md, plots each run, and
// with --video renders DIR/video.mp4: the scenes and funnels on one time axis.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "cli/video_flags.h"

namespace ppcbed {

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

}  // namespace ppcbed
