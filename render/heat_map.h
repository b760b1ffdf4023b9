// Heat-map PNGs of a sweep: one panel per controller over the grid's one or two axes, side by
// side on a shared colour scale, with labelled axes and a colour bar (or a legend for the
// run status). Drawn with OpenCV's imgproc and written with imgcodecs.
#pragma once

#include <string>
#include <vector>

namespace ppcbed {

struct HeatMapAxis {
  std::string label;           // e.g. "initial.x1"
  std::vector<double> values;  // one per cell column (x) or row (y)
};

struct HeatMapPanel {
  std::string title;           // e.g. the controller
  std::vector<double> cells;   // y-major: cells[iy * nx + ix]; NaN = no value
};

struct HeatMapSpec {
  std::string title;           // e.g. "settling time [s]"
  HeatMapAxis x, y;            // y.values empty: a one-axis strip
  std::vector<HeatMapPanel> panels;
  // Categorical maps (the run status): cell values index `categories`, drawn in fixed colours
  // with a legend. Otherwise a continuous colour scale from the finite values.
  std::vector<std::string> categories;
  std::string missing_label = "none";  // legend text for NaN cells of a continuous map
};

// Throws std::runtime_error naming the path when the PNG cannot be written.
void WriteHeatMap(const std::string& path, const HeatMapSpec& spec);

}  // namespace ppcbed
