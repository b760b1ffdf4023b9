#include "heat_map.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "number_format.h"
#include "plot_panel.h"

namespace ppcbed {
namespace {

constexpr int kPlot = 420;     // plot area, px
constexpr int kLeft = 110, kTop = 70, kBottom = 80, kGap = 60, kBar = 150;
const cv::Scalar kInk(30, 30, 30), kMissing(215, 215, 215), kWhite(255, 255, 255);

// Status colours (BGR): ok green, violated orange, diverged dark red, unbounded yellow,
// invalid purple, interrupted grey.
cv::Scalar CategoryColour(const std::string& name) {
  if (name == "ok") return {90, 170, 60};
  if (name == "violated") return {40, 140, 245};
  if (name == "diverged") return {40, 40, 170};
  if (name == "unbounded") return {40, 200, 230};
  if (name == "invalid") return {160, 60, 150};
  return {150, 150, 150};
}

std::string Tick(double x) { return FormatSignificant(x, 3, FormatDouble(x)); }

void Text(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.5, int thickness = 1,
          bool centre = false) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
  if (centre) at.x -= size.width / 2;
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, thickness, cv::LINE_AA);
}

cv::Scalar Viridis(double t) {
  cv::Mat one(1, 1, CV_8UC1, cv::Scalar(std::clamp(t, 0.0, 1.0) * 255.0));
  cv::Mat colour;
  cv::applyColorMap(one, colour, cv::COLORMAP_VIRIDIS);
  const cv::Vec3b c = colour.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

}  // namespace

void WriteHeatMap(const std::string& path, const HeatMapSpec& spec) {
  const int nx = static_cast<int>(spec.x.values.size());
  const int ny = spec.y.values.empty() ? 1 : static_cast<int>(spec.y.values.size());
  const int panels = static_cast<int>(spec.panels.size());
  const bool categorical = !spec.categories.empty();
  const int plot_h = spec.y.values.empty() ? kPlot / 6 : kPlot;
  const int width = kLeft + panels * kPlot + (panels - 1) * kGap + kBar;
  const int height = kTop + plot_h + kBottom;
  cv::Mat image(height, width, CV_8UC3, kWhite);

  double lo = INFINITY, hi = -INFINITY;
  for (const auto& panel : spec.panels) {
    for (double v : panel.cells) {
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (!(hi > lo)) hi = lo + 1.0;  // one value (or none): a flat scale
  auto colour_of = [&](double v) {
    if (!std::isfinite(v)) return kMissing;
    if (categorical) return CategoryColour(spec.categories[static_cast<size_t>(v)]);
    return Viridis((v - lo) / (hi - lo));
  };

  Text(image, spec.title, {width / 2, 28}, 0.75, 2, true);
  for (int p = 0; p < panels; ++p) {
    const int x0 = kLeft + p * (kPlot + kGap);
    const HeatMapPanel& panel = spec.panels[static_cast<size_t>(p)];
    Text(image, panel.title, {x0 + kPlot / 2, kTop - 12}, 0.6, 1, true);
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        // Row 0 of y at the bottom, as on a plot.
        const cv::Point a(x0 + ix * kPlot / nx, kTop + plot_h - (iy + 1) * plot_h / ny);
        const cv::Point b(x0 + (ix + 1) * kPlot / nx, kTop + plot_h - iy * plot_h / ny);
        cv::rectangle(image, a, b, colour_of(panel.cells[static_cast<size_t>(iy * nx + ix)]), cv::FILLED);
      }
    }
    cv::rectangle(image, {x0, kTop}, {x0 + kPlot, kTop + plot_h}, kInk, 1);
    // x ticks: first, middle, last cell centres.
    for (int ix : {0, nx / 2, nx - 1}) {
      const int cx = x0 + (2 * ix + 1) * kPlot / (2 * nx);
      cv::line(image, {cx, kTop + plot_h}, {cx, kTop + plot_h + 5}, kInk);
      Text(image, Tick(spec.x.values[static_cast<size_t>(ix)]), {cx, kTop + plot_h + 22}, 0.45, 1, true);
    }
    Text(image, spec.x.label, {x0 + kPlot / 2, kTop + plot_h + 50}, 0.55, 1, true);
    if (!spec.y.values.empty() && p == 0) {
      for (int iy : {0, ny / 2, ny - 1}) {
        const int cy = kTop + plot_h - (2 * iy + 1) * plot_h / (2 * ny);
        cv::line(image, {x0 - 5, cy}, {x0, cy}, kInk);
        Text(image, Tick(spec.y.values[static_cast<size_t>(iy)]), {x0 - 60, cy + 5}, 0.45);
      }
      Text(image, spec.y.label, {8, kTop - 30}, 0.55);
    }
  }

  // Colour bar or legend at the right.
  const int bx = width - kBar + 25;
  if (categorical) {
    for (size_t c = 0; c < spec.categories.size(); ++c) {
      const int y = kTop + 10 + static_cast<int>(c) * 28;
      cv::rectangle(image, {bx, y}, {bx + 18, y + 18}, CategoryColour(spec.categories[c]), cv::FILLED);
      Text(image, spec.categories[c], {bx + 26, y + 15});
    }
  } else {
    const int bar_h = plot_h;
    for (int i = 0; i < bar_h; ++i) {
      cv::line(image, {bx, kTop + bar_h - i}, {bx + 18, kTop + bar_h - i}, Viridis(static_cast<double>(i) / bar_h));
    }
    cv::rectangle(image, {bx, kTop}, {bx + 18, kTop + bar_h}, kInk, 1);
    Text(image, Tick(hi), {bx + 24, kTop + 10}, 0.45);
    Text(image, Tick(lo), {bx + 24, kTop + bar_h}, 0.45);
    const int my = std::min(height - 12, kTop + bar_h + 30);
    cv::rectangle(image, {bx, my - 14}, {bx + 18, my}, kMissing, cv::FILLED);
    Text(image, spec.missing_label, {bx + 24, my}, 0.45);
  }
  WritePng(path, image);
}

}  // namespace ppcbed
