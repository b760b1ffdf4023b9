#include "run_table.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace ppcbed {
namespace {

std::string Cell(const nlohmann::json& value, const char* format) {
  if (value.is_null()) return "–";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value.get<double>());
  return buffer;
}

}  // namespace

std::string RunTable(const std::vector<std::string>& run_dirs) {
  std::string table =
      "| run | controller | status | max \\|e\\|/P | settling [s] | peak \\|u\\| [N] | saturated | IAE [m·s] | final δ [1/s] |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& dir : run_dirs) {
    const std::filesystem::path file = std::filesystem::path(dir) / "summary.json";
    std::ifstream in(file);
    if (!in) throw std::runtime_error("no summary.json in '" + dir + "'");
    nlohmann::json s;
    try {
      s = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& error) {
      throw std::runtime_error("'" + file.string() + "' is not valid JSON: " + error.what());
    }
    std::string status = s.value("status", "?");
    if (!s["failure"].is_null()) status += " at " + Cell(s["failure"]["time"], "%.3f") + " s";
    const nlohmann::json& finals = s["final_signals"];
    const nlohmann::json delta = finals.contains("delta") ? finals["delta"] : nlohmann::json(nullptr);
    table += "| " + std::filesystem::path(dir).filename().string() + " | " + s.value("controller", "?") + " | " + status +
             " | " + Cell(s["max_e_over_P"], "%.3f") + " | " + Cell(s["settling_time"], "%.3f") + " | " +
             Cell(s["peak_abs_u"], "%.2f") + " | " + Cell(s["saturated_fraction"], "%.3f") + " | " +
             Cell(s["iae"], "%.4f") + " | " + Cell(delta, "%.3f") + " |\n";
  }
  return table;
}

}  // namespace ppcbed
