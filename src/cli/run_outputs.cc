#include "run_outputs.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "csv_trace.h"

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

const char* const kRunFiles[] = {"trace.csv", "summary.json", "scenario.resolved.yaml", "trace.csv.partial",
                                 "summary.json.partial", "scenario.resolved.yaml.partial"};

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

std::string SummaryJson(const PreparedRun& run, const RunMetrics& m, double wall_time_s) {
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
  return j.dump(2) + "\n";
}

RunReport ExecuteRun(PreparedRun& run, const std::string& out_dir, const std::atomic<bool>* stop) {
  RunReport report;
  report.out_dir = out_dir;
  const fs::path dir(out_dir);
  WriteFileAtomically((dir / "scenario.resolved.yaml").string(), run.resolved_yaml);

  CsvTraceWriter trace((dir / "trace.csv").string());
  const auto start = std::chrono::steady_clock::now();
  report.metrics = SimulatePrepared(run, &trace, stop);
  trace.Close();
  report.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteFileAtomically((dir / "summary.json").string(), SummaryJson(run, report.metrics, report.wall_time_s));
  return report;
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
