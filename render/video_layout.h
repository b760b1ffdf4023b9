// Where things go in a video frame: one column per run (a run alone fills the frame; a
// comparison puts two side by side), each column the 3D scene on top and its figures below
// (funnel, δ when the controller adapts one, inputs), on one time axis. GL pixel rectangles,
// origin bottom left.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace ppcbed {

struct ColumnLayout {
  mjrRect column;
  mjrRect scene;
  std::vector<mjrRect> figures;  // top to bottom
};

// `figure_counts[i]`: the figures of column i (2 or 3).
std::vector<ColumnLayout> LayoutColumns(int width, int height, const std::vector<int>& figure_counts);

}  // namespace ppcbed
