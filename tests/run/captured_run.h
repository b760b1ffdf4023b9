// A scenario run through the same path as `ppcbed run`, with its trace kept in memory.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "run/prepared_run.h"
#include "trace_capture.h"

namespace ppcbed::testing {

struct CapturedRun {
  RunMetrics metrics;
  TraceCapture trace;
};

// max_i |a_i − b_i| over the common length.
inline double MaxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

inline CapturedRun RunCaptured(const std::string& scenario_file, const std::vector<std::string>& sets = {}) {
  PreparedRun run = PrepareRun(scenario_file, sets);
  CapturedRun outcome;
  outcome.metrics = SimulatePrepared(run, &outcome.trace);  // the sampled or, for ode.continuous, the continuous loop
  return outcome;
}

}  // namespace ppcbed::testing
