// summary.json of a run, and the JSON conventions every ppcbed JSON file shares.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "loop/run_metrics.h"
#include "run/prepared_run.h"

namespace ppcbed {

using Json = nlohmann::ordered_json;

// A number, or null when it is not finite (JSON has no NaN or infinity).
Json JsonNumber(double x);

// Reads a JSON file. Throws InputError naming the file when it is missing or not valid JSON.
Json ReadJsonFile(const std::string& path);

// What summary.json says of a run's video (render/ fills it from its VideoResult).
struct VideoSummary {
  std::string file;  // relative to the run folder
  int width = 0, height = 0;
  double fps = 0;
  long frames = 0, planned_frames = 0;
  bool complete = false;
  double render_seconds = 0;
};

// summary.json text for a finished (or ended) run; `video` null: "video": null.
std::string SummaryJson(const PreparedRun& run, const RunMetrics& metrics, double wall_time_s,
                        const VideoSummary* video = nullptr);

}  // namespace ppcbed
