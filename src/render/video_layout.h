// Where things go in a video frame: one column per run (a run alone fills the frame; a
// comparison puts them side by side), each column the 3D scene on top and its plots below.
#pragma once

#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include <vector>

namespace ppcbed {

struct ColumnLayout {
  mjrRect scene;   // GL pixels, origin bottom left (where MuJoCo draws)
  cv::Rect scene_image;  // the same in image pixels, origin top left
  cv::Rect plots;  // image pixels
};

std::vector<ColumnLayout> LayoutColumns(int width, int height, int columns);

}  // namespace ppcbed
