// A comparison table of finished runs, read back from their summary.json files.
#pragma once

#include <string>
#include <vector>

namespace ppcbed {

// Markdown table, one row per run folder: status, max |e|/P, settling time, peak |u|,
// time in saturation, IAE, final δ. Throws std::runtime_error naming a folder without a
// readable summary.json.
std::string RunTable(const std::vector<std::string>& run_dirs);

}  // namespace ppcbed
