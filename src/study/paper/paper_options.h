// What the paper study runs and where it writes (study/paper/paper.h).
#pragma once

#include <string>

namespace ppcbed {

struct PaperOptions {
  std::string scenario_dir;  // holds e1_*.yaml … e4_*.yaml
  std::string out_dir = "runs/paper";
  bool force = false;
};

}  // namespace ppcbed
