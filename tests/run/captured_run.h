// A scenario run through the same path as `ppcbed run`, with its trace kept in memory.
#pragma once

#include <string>
#include <vector>

#include "prepared_run.h"
#include "trace_capture.h"

namespace ppcbed::testing {

struct CapturedRun {
  RunMetrics metrics;
  TraceCapture trace;
};

inline CapturedRun RunCaptured(const std::string& scenario_file, const std::vector<std::string>& sets = {}) {
  PreparedRun run = PrepareRun(scenario_file, sets);
  CapturedRun outcome;
  outcome.metrics = Simulate(*run.plant, *run.controller, run.options, &outcome.trace);
  return outcome;
}

}  // namespace ppcbed::testing
