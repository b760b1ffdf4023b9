#include "video_layout.h"

#include <cmath>
#include <stdexcept>

namespace ppcbed {

std::vector<ColumnLayout> LayoutColumns(int width, int height, const std::vector<int>& figure_counts) {
  const int columns = static_cast<int>(figure_counts.size());
  if (columns < 1) throw std::invalid_argument("a video needs at least one column");
  std::vector<ColumnLayout> out;
  for (int c = 0; c < columns; ++c) {
    ColumnLayout layout;
    const int left = width * c / columns, right = width * (c + 1) / columns;
    layout.column = {left, 0, right - left, height};
    // Shares of the height, top to bottom: scene, then the figures (funnel gets the most).
    const std::vector<double> shares = figure_counts[static_cast<size_t>(c)] == 3
                                           ? std::vector<double>{0.34, 0.27, 0.17, 0.22}
                                           : std::vector<double>{0.40, 0.32, 0.28};
    int top = height;
    double cumulative = 0;
    for (size_t i = 0; i < shares.size(); ++i) {
      cumulative += shares[i];
      const int bottom = i + 1 == shares.size() ? 0 : height - static_cast<int>(std::lround(cumulative * height));
      const mjrRect rect = {left, bottom, right - left, top - bottom};
      if (i == 0) {
        layout.scene = rect;
      } else {
        layout.figures.push_back(rect);
      }
      top = bottom;
    }
    out.push_back(layout);
  }
  return out;
}

}  // namespace ppcbed
