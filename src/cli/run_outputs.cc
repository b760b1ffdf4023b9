#include "run_outputs.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "config_error.h"
#include "csv_trace.h"
#include "model_cache.h"
#include "trace_feed.h"

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

const char* const kRunFiles[] = {"trace.csv",         "summary.json",         "scenario.resolved.yaml",
                                 "trace.csv.partial", "summary.json.partial", "scenario.resolved.yaml.partial",
                                 "video.mp4",         "video.partial.mp4",    "plot.png",
                                 "plot.partial.png"};

nlohmann::ordered_json Number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void PrepareOutputFolder(const std::string& out_dir, bool force) {
  std::error_code error;
  fs::create_directories(out_dir, error);
  if (error) throw std::runtime_error("cannot create output folder '" + out_dir + "': " + error.message());
  for (const char* name : kRunFiles) {
    const fs::path file = fs::path(out_dir) / name;
    if (!fs::exists(file)) continue;
    if (!force) {
      throw std::runtime_error("output folder '" + out_dir + "' already holds a run (" + name +
                               "); choose another --out or pass --force to replace it");
    }
    fs::remove(file);
  }
}

std::string SummaryJson(const PreparedRun& run, const RunMetrics& m, double wall_time_s, const VideoResult* video,
                        const std::string& video_file) {
  nlohmann::ordered_json j;
  j["status"] = ToString(m.status);
  j["reason"] = m.reason;
  j["scenario"] = run.scenario_file;
  j["engine"] = run.scenario.engine;
  j["model"] = run.scenario.model;
  j["controller"] = run.controller_name;
  j["duration"] = run.options.duration;
  j["end_time"] = m.end_time;
  j["control_period"] = run.options.control_period;
  j["control_updates"] = m.control_updates;
  if (m.failure_time) {
    j["failure"] = {{"time", *m.failure_time}, {"signal", m.failure_signal}, {"value", Number(m.failure_value)}};
  } else {
    j["failure"] = nullptr;
  }
  j["input_limit"] = run.plant->input_limit();
  j["max_e_over_P"] = m.has_funnel ? Number(m.max_e_over_P) : nlohmann::ordered_json(nullptr);
  j["peak_abs_u"] = m.peak_abs_u;
  j["peak_abs_v"] = Number(m.peak_abs_v);
  j["settling_band"] = m.settling_band;
  j["settling_time"] = m.settling_time ? nlohmann::ordered_json(*m.settling_time) : nlohmann::ordered_json(nullptr);
  j["final_abs_e"] = Number(m.final_abs_e);
  j["iae"] = Number(m.iae);
  j["saturated_fraction"] = m.saturated_fraction;
  j["warnings"] = m.warnings;
  nlohmann::ordered_json final_signals = nlohmann::ordered_json::object();
  for (const auto& [name, value] : m.final_signals) final_signals[name] = Number(value);
  j["final_signals"] = final_signals;
  j["wall_time_s"] = wall_time_s;
  if (video != nullptr) {
    j["video"] = {{"file", video_file},
                  {"codec", "h264"},
                  {"width", run.scenario.video.width},
                  {"height", run.scenario.video.height},
                  {"fps", run.scenario.video.fps},
                  {"frames", video->frames},
                  {"planned_frames", video->planned_frames},
                  {"complete", video->complete},
                  {"render_seconds", video->seconds}};
  } else {
    j["video"] = nullptr;
  }
  return j.dump(2) + "\n";
}

namespace {

// How a run ended, for the last frames of its video ("" when it finished).
std::string EndNote(const RunMetrics& m) {
  if (m.status == RunStatus::kOk) return "";
  std::string note = std::string(ToString(m.status)) + " at t = " + FormatDouble(m.end_time) + " s";
  if (!m.failure_signal.empty()) note += " (" + m.failure_signal + ")";
  return note;
}

VideoColumn ColumnFor(const PreparedRun& run, const mjModel* model) {
  VideoColumn c;
  c.model = model;
  c.model_label = "'" + run.scenario.model + "'";
  c.binding = run.scenario.plant;
  c.duration = run.options.duration;
  c.input_limit = run.plant->input_limit();
  c.caption = run.controller_name + "   " + fs::path(run.scenario_file).filename().string();
  for (const auto& name : run.controller->signal_names()) {
    c.has_funnel = c.has_funnel || name == "P";
    c.has_index = c.has_index || name == "p";
    c.has_delta = c.has_delta || name == "delta";
  }
  return c;
}

}  // namespace

RunReport ExecuteRun(PreparedRun& run, const std::string& out_dir, const std::atomic<bool>* stop) {
  std::vector<PreparedRun> runs;
  runs.push_back(std::move(run));
  std::vector<RunReport> reports = ExecuteRuns(runs, {out_dir}, stop, nullptr, nullptr);
  run = std::move(runs.front());
  return reports.front();
}

std::vector<RunReport> ExecuteRuns(std::vector<PreparedRun>& runs, const std::vector<std::string>& out_dirs,
                                   const std::atomic<bool>* stop, const VideoRequest* video,
                                   std::optional<VideoResult>* video_result) {
  if (runs.size() != out_dirs.size()) throw std::invalid_argument("one output folder per run");
  // The video first: a bad camera or a missing encoder stops everything before it runs.
  std::unique_ptr<VideoRecorder> recorder;
  std::vector<SharedModel> video_models;
  if (video != nullptr) {
    std::vector<VideoColumn> columns;
    for (const auto& run : runs) {
      if (run.scenario.model.empty()) {
        throw ConfigError(run.scenario_file +
                          ": model: a video draws the MJCF scene, and this scenario names no model (add one, e.g. "
                          "--set model=models/msd.xml)");
      }
      video_models.push_back(run.model ? run.model : SharedModel(LoadScenarioModel(run.scenario)));
      columns.push_back(ColumnFor(run, video_models.back().get()));
    }
    recorder = std::make_unique<VideoRecorder>(columns, runs.front().scenario.video, video->path);
  }

  const size_t n = runs.size();
  std::vector<RunReport> reports(n);
  std::vector<std::unique_ptr<CsvTraceWriter>> traces;
  std::vector<std::unique_ptr<TraceFeed>> feeds;
  for (size_t i = 0; i < n; ++i) {
    reports[i].out_dir = out_dirs[i];
    const fs::path dir(out_dirs[i]);
    WriteFileAtomically((dir / "scenario.resolved.yaml").string(), runs[i].resolved_yaml);
    traces.push_back(std::make_unique<CsvTraceWriter>((dir / "trace.csv").string()));
    feeds.push_back(std::make_unique<TraceFeed>(traces.back().get()));
  }

  std::vector<std::exception_ptr> failures(n);
  auto simulate = [&](size_t i) {
    const auto start = std::chrono::steady_clock::now();
    try {
      reports[i].metrics = SimulatePrepared(runs[i], feeds[i].get(), stop);
      traces[i]->Close();
    } catch (...) {
      failures[i] = std::current_exception();
    }
    reports[i].wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    feeds[i]->Close(failures[i] ? "failed" : EndNote(reports[i].metrics));
  };
  std::vector<std::thread> threads;
  if (recorder || n > 1) {
    for (size_t i = 0; i < n; ++i) threads.emplace_back(simulate, i);
  } else {
    simulate(0);
  }

  std::exception_ptr render_failure;
  std::optional<VideoResult> result;
  if (recorder) {
    std::vector<TraceFeed*> feed_pointers;
    for (auto& f : feeds) feed_pointers.push_back(f.get());
    try {
      result = recorder->Record(feed_pointers, stop, video->progress);
    } catch (...) {
      render_failure = std::current_exception();
    }
    recorder.reset();  // the GL context ends with the video
  }
  for (auto& t : threads) t.join();
  for (auto& f : failures) {
    if (f) std::rethrow_exception(f);
  }

  for (size_t i = 0; i < n; ++i) {
    RunMetrics& m = reports[i].metrics;
    if (result && result->interrupted && m.status == RunStatus::kOk) {
      m.status = RunStatus::kInterrupted;
      m.reason = "interrupted while rendering the video (frame " + std::to_string(result->frames) + " of " +
                 std::to_string(result->planned_frames) + "); the simulation had finished";
    }
    const std::string video_file =
        result ? fs::relative(fs::absolute(result->path), fs::absolute(out_dirs[i])).string() : std::string();
    WriteFileAtomically((fs::path(out_dirs[i]) / "summary.json").string(),
                        SummaryJson(runs[i], m, reports[i].wall_time_s, result ? &*result : nullptr, video_file));
  }
  if (render_failure) std::rethrow_exception(render_failure);
  if (video_result) *video_result = result;
  return reports;
}

int ExitCodeFor(RunStatus status) {
  switch (status) {
    case RunStatus::kOk: return 0;
    case RunStatus::kViolated: return 3;
    case RunStatus::kDiverged: return 4;
    case RunStatus::kInterrupted: return 130;
  }
  return 1;
}

}  // namespace ppcbed
