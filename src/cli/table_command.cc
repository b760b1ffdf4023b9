#include "table_command.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

#include "input_error.h"
#include "number_format.h"
#include "output_layout.h"
#include "subcommands.h"
#include "summary_json.h"

namespace ppcbed {
namespace {

std::string Cell(const Json& value, int digits) {
  return value.is_number() ? FormatFixed(value.get<double>(), digits) : "–";
}

}  // namespace

std::string RunTable(const std::vector<std::string>& run_dirs) {
  std::string table =
      "| run | controller | status | max \\|e\\|/P | settling [s] | peak \\|u\\| [N] | saturated | IAE [m·s] | final δ [1/s] |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& dir : run_dirs) {
    const std::filesystem::path file = std::filesystem::path(dir) / "summary.json";
    if (!std::filesystem::exists(file)) throw InputError("no summary.json in '" + dir + "'");
    Json s = ReadJsonFile(file.string());
    std::string status = s.value("status", "?");
    if (!s["failure"].is_null()) status += " at " + Cell(s["failure"]["time"], 3) + " s";
    const Json& finals = s["final_signals"];
    const char* decay = RoleColumn(OutputRole::kDecayRate);
    const Json delta = finals.contains(decay) ? finals[decay] : Json(nullptr);
    table += "| " + std::filesystem::path(dir).filename().string() + " | " + s.value("controller", "?") + " | " + status +
             " | " + Cell(s["max_e_over_P"], 3) + " | " + Cell(s["settling_time"], 3) + " | " + Cell(s["peak_abs_u"], 2) +
             " | " + Cell(s["saturated_fraction"], 3) + " | " + Cell(s["iae"], 4) + " | " + Cell(delta, 3) + " |\n";
  }
  return table;
}

Subcommand AddTableCommand(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  CLI::App* table = app.add_subcommand("table", "print a markdown table comparing finished runs");
  table->add_option("runs", *dirs, "run folders (each with a summary.json)")->required();
  return {table, [dirs] {
            std::cout << RunTable(*dirs);
            return 0;
          }};
}

}  // namespace ppcbed
