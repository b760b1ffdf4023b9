// A markdown comparison of finished runs, read back from their summary.json files: `ppcbed
// table` prints it, `compare` prints it and writes it as compare.md.
#pragma once

#include <string>
#include <vector>

namespace ppcbed {

// One row per run folder: status, max |e|/P, settling time, peak |u|, time in saturation,
// IAE, final δ (the kDecayRate signal). Throws InputError naming a folder without a readable
// summary.json.
std::string RunTable(const std::vector<std::string>& run_dirs);

}  // namespace ppcbed
