#include "render/video_layout.h"

#include <cmath>
#include <stdexcept>

namespace ppcbed {

namespace {
constexpr double kSceneShare = 0.36;  // of the height; the plots get the rest
}  // namespace

std::vector<ColumnLayout> LayoutColumns(int width, int height, int columns) {
  if (columns < 1) throw std::invalid_argument("a video needs at least one column");
  const int scene_height = static_cast<int>(std::lround(kSceneShare * height));
  std::vector<ColumnLayout> out;
  for (int c = 0; c < columns; ++c) {
    const int left = width * c / columns, right = width * (c + 1) / columns;
    ColumnLayout layout;
    layout.scene = {left, height - scene_height, right - left, scene_height};
    layout.scene_image = {left, 0, right - left, scene_height};
    layout.plots = {left, scene_height, right - left, height - scene_height};
    out.push_back(layout);
  }
  return out;
}

}  // namespace ppcbed
