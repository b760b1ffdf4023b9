// A run's output folder: scenario.resolved.yaml (before the run), trace.csv (streamed) and
// summary.json (after), each appearing complete or not at all (output_file.h). The folder
// guard that refuses to mix two runs' files lives here too, for every command's outputs.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "loop/run_metrics.h"
#include "run/prepared_run.h"
#include "run/summary_json.h"
#include "trace/background_trace_sink.h"
#include "trace/trace_writer.h"

namespace ppcbed {

struct RunReport {
  RunMetrics metrics;
  double wall_time_s = 0.0;
  std::string out_dir;
};

// Creates `dir` and takes its lock for this process (folder_lock.h: InputError while another
// process writes it); when it holds any of `marks`, refuses it (InputError: "output folder
// 'dir' already holds <what> (<file>); <hint>") unless `force`, which removes them. Throws
// IoError when the folder cannot be created.
void ClaimOutputFolder(const std::string& dir, const std::vector<std::string>& marks, bool force,
                       const std::string& what,
                       const std::string& hint = "choose another --out or pass --force to replace it");

// Removes `file` when it is a file or a link (what ppcbed writes); a folder in its place is
// refused (InputError naming it), never removed. False when there was nothing.
bool RemoveOwnFile(const std::filesystem::path& file);

// The guard for a run's own files (trace, summary, resolved scenario, video, plot).
void PrepareOutputFolder(const std::string& out_dir, bool force);

// The files of one run. The constructor writes scenario.resolved.yaml and opens trace.csv.
class RunFolder {
 public:
  // Throws IoError.
  RunFolder(const PreparedRun& run, std::string dir);
  // The trace's sink: formatting and writing happen on a worker thread (background_trace_sink.h).
  TraceSink* trace() { return &trace_; }
  const std::string& dir() const { return dir_; }
  // After the simulation: trace.csv takes its final name. Throws IoError.
  void CloseTrace() {
    trace_.Finish();
    csv_.Close();
  }
  // summary.json, last. Throws IoError.
  void WriteSummary(const PreparedRun& run, const RunMetrics& metrics, double wall_time_s,
                    const VideoSummary* video = nullptr) const;

 private:
  std::string dir_;
  CsvTraceWriter csv_;
  BackgroundTraceSink trace_{&csv_};
};

// Runs `run` into `out_dir` (which PrepareOutputFolder has claimed) and writes its three files;
// with `copy`, every trace row also goes there (a binding's arrays). Throws IoError on a write
// failure.
RunReport ExecuteRun(PreparedRun& run, const std::string& out_dir, const std::atomic<bool>* stop = nullptr,
                     TraceSink* copy = nullptr);

}  // namespace ppcbed
