#include "study/run_table.h"

#include <algorithm>
#include <array>
#include <filesystem>

#include "base/input_error.h"
#include "base/number_format.h"
#include "run/summary_json.h"
#include "trace/output_layout.h"

namespace ppcbed {
namespace {

std::string Cell(const Json& value, int digits) {
  return value.is_number() ? FormatFixed(value.get<double>(), digits) : "–";
}

// A run folder's name as one table cell: control characters as \n-style escapes, '|' escaped.
std::string NameCell(const std::string& name) {
  std::string cell;
  for (const unsigned char c : name) {
    if (c == '\n') cell += "\\n";
    else if (c == '\t') cell += "\\t";
    else if (c < 0x20 || c == 0x7f) cell += "\\x" + std::string(1, "0123456789abcdef"[c >> 4]) + "0123456789abcdef"[c & 15];
    else if (c == '|') cell += "\\|";
    else cell += static_cast<char>(c);
  }
  return cell;
}

}  // namespace

namespace {

// The spec's cells, when any run of the table was judged against a spec: section.
std::string SpecCells(const Json& spec) {
  if (spec.is_null()) return " – | – | – |";
  return std::string(" ") + (spec.value("kept", false) ? "kept" : "lost") + " | " + Cell(spec["max_e_over_rho"], 3) +
         " | " + Cell(spec["first_exit"], 3) + " |";
}

// "[N]" and "[m·s]" when every run's summary states the same units, else the symbols "[u]" and
// "[x1·s]" (ODE runs carry no units; a table may mix plants).
std::array<std::string, 2> UnitLabels(const std::vector<Json>& summaries) {
  const Json& first = summaries.front()["units"];
  const bool shared = first.is_object() && std::all_of(summaries.begin(), summaries.end(), [&](const Json& s) {
                        return s.contains("units") && s["units"] == first;
                      });
  if (!shared) return {"[u]", "[x1·s]"};
  return {"[" + first["u"].get<std::string>() + "]", "[" + first["x1"].get<std::string>() + "·s]"};
}

}  // namespace

std::string RunTable(const std::vector<std::string>& run_dirs) {
  std::vector<Json> summaries;
  bool any_spec = false;
  for (const auto& dir : run_dirs) {
    const std::filesystem::path file = std::filesystem::path(dir) / "summary.json";
    if (!std::filesystem::exists(file)) throw InputError("no summary.json in '" + dir + "'");
    summaries.push_back(ReadJsonFile(file.string()));
    any_spec = any_spec || (summaries.back().contains("spec") && !summaries.back()["spec"].is_null());
  }
  const std::array<std::string, 2> units = UnitLabels(summaries);
  std::string table = "| run | controller | status | max \\|e\\|/P | settling [s] | peak \\|u\\| " + units[0] +
                      " | saturated | IAE " + units[1] + " | final δ [1/s] |";
  table += any_spec ? " spec | max \\|e\\|/ρ | first exit [s] |\n" : "\n";
  table += any_spec ? "|---|---|---|---|---|---|---|---|---|---|---|---|\n" : "|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < run_dirs.size(); ++i) {
    const Json& s = summaries[i];
    std::string status = s.value("status", "?");
    if (!s["failure"].is_null()) status += " at " + Cell(s["failure"]["time"], 3) + " s";
    const Json& finals = s["final_signals"];
    const char* decay = RoleColumn(OutputRole::kDecayRate);
    const Json delta = finals.contains(decay) ? finals[decay] : Json(nullptr);
    table += "| " + NameCell(std::filesystem::path(run_dirs[i]).filename().string()) + " | " + s.value("controller", "?") + " | " +
             status + " | " + Cell(s["max_e_over_P"], 3) + " | " + Cell(s["settling_time"], 3) + " | " +
             Cell(s["peak_abs_u"], 2) + " | " + Cell(s["saturated_fraction"], 3) + " | " + Cell(s["iae"], 4) + " | " +
             Cell(delta, 3) + " |";
    table += any_spec ? SpecCells(s.contains("spec") ? s["spec"] : Json(nullptr)) + "\n" : "\n";
  }
  return table;
}

}  // namespace ppcbed
