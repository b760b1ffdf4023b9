// Writes one run into its output folder: scenario.resolved.yaml (before the run),
// trace.csv (streamed) and summary.json (after), each appearing complete or not at all.
#pragma once

#include <atomic>
#include <string>

#include "prepared_run.h"
#include "run_metrics.h"

namespace ppcbed {

struct RunReport {
  RunMetrics metrics;
  double wall_time_s = 0.0;
  std::string out_dir;
};

// Refuses a folder that already holds a run's files unless `force` (then removes them).
// Throws std::runtime_error naming the folder.
void PrepareOutputFolder(const std::string& out_dir, bool force);

// Runs `run` and writes the three files. Throws std::runtime_error on a write failure.
RunReport ExecuteRun(PreparedRun& run, const std::string& out_dir, const std::atomic<bool>* stop = nullptr);

// summary.json text for a finished (or ended) run.
std::string SummaryJson(const PreparedRun& run, const RunMetrics& metrics, double wall_time_s);

// Process exit code for a run status: 0 ok, 3 violated, 4 diverged, 130 interrupted.
int ExitCodeFor(RunStatus status);

}  // namespace ppcbed
