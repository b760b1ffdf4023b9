// Publication plots of a finished run, read back from its trace.csv and summary.json: the
// tracking error inside its funnel (±P, and ±p for sappc; linear and log scale), the decay rate δ(t), and the
// commanded and applied input with the ±ū lines, stacked on one time axis in one PNG.
#pragma once

#include <string>

namespace ppcbed {

// Colours of the series (BGR), fixed so that tests and readers can rely on them.
struct PlotColours {
  static constexpr unsigned char kError[3] = {180, 80, 20};     // e: blue
  static constexpr unsigned char kFunnel[3] = {30, 30, 200};    // ±P: red
  static constexpr unsigned char kIndex[3] = {40, 160, 240};    // ±p: orange
  static constexpr unsigned char kDelta[3] = {60, 140, 40};     // δ: green
  static constexpr unsigned char kCommand[3] = {150, 150, 150}; // v: grey
  static constexpr unsigned char kApplied[3] = {180, 80, 20};   // u: blue
};

// Writes `out_png` (2400 px wide, one 520 px panel per plot) from the run in `run_dir`. Throws std::runtime_error
// naming a missing or unreadable file.
void PlotRun(const std::string& run_dir, const std::string& out_png);

}  // namespace ppcbed
