// The sweep the study tests share: E2 (ODE, fast) over x1(0) with both controllers, 2 × 9 runs
// of 3 s, into `out`.
#pragma once

#include <filesystem>

#include "study/sweep/sweep.h"
#include "test_support.h"

namespace ppcbed::testing {

inline SweepOptions E2Sweep(const std::filesystem::path& out) {
  SweepOptions o;
  o.scenario = SourcePath("scenarios/paper/e2_gppc.yaml");
  o.grids = {"initial.x1=1:9:9"};
  o.sets = {"duration=3"};
  o.controllers = {"sappc", "gppc"};
  o.out_dir = out.string();
  return o;
}

}  // namespace ppcbed::testing
