// Writes runs into their output folders: scenario.resolved.yaml (before the run),
// trace.csv (streamed) and summary.json (after), each appearing complete or not at all;
// with a video, video.mp4 rendered while the runs simulate (render/video_recorder.h).
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "prepared_run.h"
#include "run_metrics.h"
#include "video_recorder.h"

namespace ppcbed {

struct RunReport {
  RunMetrics metrics;
  double wall_time_s = 0.0;
  std::string out_dir;
};

struct VideoRequest {
  std::string path;  // the MP4 file
  std::function<void(long, long)> progress;
};

// Refuses a folder that already holds a run's files unless `force` (then removes them).
// Throws std::runtime_error naming the folder.
void PrepareOutputFolder(const std::string& out_dir, bool force);

// Runs `run` and writes the three files. Throws std::runtime_error on a write failure.
RunReport ExecuteRun(PreparedRun& run, const std::string& out_dir, const std::atomic<bool>* stop = nullptr);

// Runs each of `runs` on its own thread into `out_dirs[i]`; with `video`, renders them side
// by side into one MP4 while they simulate (the GL context exists only then) and fills
// `video_result`. A stop request ends the runs and the video (playable, frames so far); a
// run whose simulation had finished before the video was stopped is summarised as
// interrupted. Throws RenderError before anything runs when the video cannot be set up,
// std::runtime_error on a write failure.
std::vector<RunReport> ExecuteRuns(std::vector<PreparedRun>& runs, const std::vector<std::string>& out_dirs,
                                   const std::atomic<bool>* stop, const VideoRequest* video,
                                   std::optional<VideoResult>* video_result);

// summary.json text for a finished (or ended) run; `video` (may be null) describes its video.
std::string SummaryJson(const PreparedRun& run, const RunMetrics& metrics, double wall_time_s,
                        const VideoResult* video = nullptr, const std::string& video_file = "");

// Process exit code for a run status: 0 ok, 3 violated, 4 diverged, 130 interrupted.
int ExitCodeFor(RunStatus status);

}  // namespace ppcbed
