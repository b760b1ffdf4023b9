// Runs side by side on shared axes, one column each: the error inside ±P (and ±p), the decay
// rate δ(t) where any run has one, and the commanded and applied inputs with ±ū. The paper's
// fig3 and fig4 and `ppcbed compare`'s figure are this.
#pragma once

#include <string>
#include <vector>

#include "render/figure_grid.h"
#include "trace/trace_reader.h"

namespace ppcbed {

struct SideBySideRun {
  std::string label;          // markup: the column's name (e.g. the controller)
  const TraceTable* trace = nullptr;
};

// `input_limit` ū (∞: no ±ū lines, the input axis follows the inputs).
GridFigure SideBySideFigure(const std::vector<SideBySideRun>& runs, double input_limit);

}  // namespace ppcbed
