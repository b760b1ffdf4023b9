#include "run/summary_json.h"

#include <cmath>
#include <fstream>

#include "base/input_error.h"

namespace ppcbed {

Json JsonNumber(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json ReadJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path + "'");
  try {
    return Json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw InputError("'" + path + "' is not valid JSON: " + error.what());
  }
}

namespace {

Json OptionalNumber(const std::optional<double>& x) { return x ? Json(*x) : Json(nullptr); }

Json SpecJson(const std::optional<SpecMetrics>& spec) {
  if (!spec) return nullptr;
  return {{"kept", spec->kept},
          {"max_e_over_rho", JsonNumber(spec->max_e_over_rho)},
          {"time_outside", spec->time_outside},
          {"first_exit", OptionalNumber(spec->first_exit)},
          {"settled", OptionalNumber(spec->settled)}};
}

Json EffortJson(const EffortMetrics& effort) {
  return {{"u_squared_integral", JsonNumber(effort.u_squared_integral)},
          {"u_total_variation", JsonNumber(effort.u_total_variation)},
          {"time_saturated", effort.time_saturated},
          {"chattering", effort.chattering}};
}

Json VideoJson(const VideoSummary* video) {
  if (video == nullptr) return nullptr;
  return {{"file", video->file},
          {"codec", "h264"},
          {"width", video->width},
          {"height", video->height},
          {"fps", video->fps},
          {"frames", video->frames},
          {"planned_frames", video->planned_frames},
          {"complete", video->complete},
          {"render_seconds", video->render_seconds}};
}

}  // namespace

std::string SummaryJson(const PreparedRun& run, const RunMetrics& m, double wall_time_s, const VideoSummary* video) {
  Json j;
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
  if (m.outside_commands > 0) j["outside_commands"] = m.outside_commands;  // a stepped episode driven from outside
  j["failure"] = m.failure_time ? Json{{"time", *m.failure_time}, {"signal", m.failure_signal},
                                       {"value", JsonNumber(m.failure_value)}}
                                : Json(nullptr);
  j["input_limit"] = run.plant->input_limit();
  const PlantUnits units = run.plant->units();
  j["units"] = units.output.empty() ? Json(nullptr) : Json{{"x1", units.output}, {"u", units.input}};
  j["max_e_over_P"] = m.has_funnel ? JsonNumber(m.max_e_over_P) : Json(nullptr);
  j["funnel_reopening"] = m.has_funnel ? JsonNumber(m.funnel_reopening) : Json(nullptr);
  j["peak_abs_u"] = m.peak_abs_u;
  j["peak_abs_v"] = JsonNumber(m.peak_abs_v);
  j["settling_band"] = m.settling_band;
  j["settling_time"] = OptionalNumber(m.settling_time);
  j["final_abs_e"] = JsonNumber(m.final_abs_e);
  j["iae"] = JsonNumber(m.iae);
  j["saturated_fraction"] = m.saturated_fraction;
  j["spec"] = SpecJson(m.spec);
  j["effort"] = EffortJson(m.effort);
  j["warnings"] = m.warnings;
  Json final_signals = Json::object();
  for (const auto& s : m.final_signals) final_signals[s.name] = JsonNumber(s.value);
  j["final_signals"] = final_signals;
  j["wall_time_s"] = wall_time_s;
  // Interpreted or compiled: the same bits either way, so like the wall time it varies.
  std::string programs;
  for (const std::string& r : run.controller->Runners()) programs += (programs.empty() ? "" : "; ") + r;
  j["programs"] = programs;
  j["video"] = VideoJson(video);
  return j.dump(2) + "\n";
}

}  // namespace ppcbed
