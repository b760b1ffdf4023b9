// Publication plots of a finished run, read back from its trace.csv and summary.json: the
// tracking error inside its funnel (±P, and ±p for sappc; linear and log scale), the decay rate δ(t), and the
// commanded and applied input with the ±ū lines, stacked on one time axis in one PNG.
#pragma once

#include <string>

#include "plot_colours.h"

namespace ppcbed {

// Writes `out_png` (2400 px wide, one 520 px panel per plot) from the run in `run_dir`. Throws InputError
// naming a missing or unreadable file.
void PlotRun(const std::string& run_dir, const std::string& out_png);

}  // namespace ppcbed
