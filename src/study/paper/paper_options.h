// What `paper` runs and where it writes (study/paper/paper_runner.h, cli/paper_command.h).
#pragma once

#include <atomic>
#include <string>

namespace ppcbed {

struct PaperOptions {
  std::string scenario_dir;  // holds e1_*.yaml … e4_*.yaml
  std::string out_dir = "runs/paper";
  bool force = false;
  const std::atomic<bool>* stop = nullptr;  // set (signal) to stop after the current run's files
};

}  // namespace ppcbed
