// Publication plots of a finished run, read back from its trace.csv and summary.json: the
// tracking error inside its funnel (±P, and ±p for sappc), the same on a log scale, the decay
// rate δ(t), and the commanded and applied input with the ±ū lines, stacked on one time axis.
// PNG, PDF or SVG from the same drawing (render/canvas.h), sized for a paper's column.
#pragma once

#include <string>

#include "render/canvas.h"
#include "render/plot_colours.h"

namespace ppcbed {

// The widths of a journal's figures: one column (3.5 in) and two columns (7.16 in), in points.
inline constexpr double kOneColumnWidth = 252.0, kTwoColumnWidth = 515.5;

struct RunPlotOptions {
  FigureFormat format = FigureFormat::kPng;
  double width = kTwoColumnWidth;  // points; the height follows from the panels
};

// "one-column" or "two-column" (the default); throws InputError naming the flag otherwise.
double ParseFigureWidth(const std::string& text, const std::string& flag);

// The plotting rectangle of panel `index` (0 = the error in its funnel) in a run plot
// `width` points wide, in points (a PNG has 300/72 pixels a point). Tests read pixels through it.
Box RunPlotPanelArea(int index, double width);

// Writes `out` from the run in `run_dir`. Throws InputError naming a missing or unreadable
// file, IoError naming an unwritable `out`.
void PlotRun(const std::string& run_dir, const std::string& out, const RunPlotOptions& options = {});

}  // namespace ppcbed
