// The one drawing surface of every figure: the run plot, the comparison and paper figures, the
// heat maps and the video's plot panels. cairo draws it into PNG, PDF or SVG from the same
// calls; Pango sets the text in DejaVu Sans with Unicode (δ, Ψ∞, θ̂, ±, ū) and Pango markup for
// sub- and superscripts ("x<sub>1</sub>", "10<sup>−3</sup>"). Coordinates are in points
// (1/72 in) from the top left; a PNG is rasterised at `pixels_per_point`, a video frame's
// canvas (ForImage) has one unit per pixel. Why cairo and not PLplot: the video needs an
// image surface to draw into every frame, and cairo's PDF and SVG keep text as text.
#pragma once

#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace ppcbed {

enum class FigureFormat { kPng, kPdf, kSvg };

// "png", "pdf" or "svg"; throws InputError naming the flag and the value otherwise.
FigureFormat ParseFigureFormat(const std::string& text, const std::string& flag);
std::string Extension(FigureFormat format);  // ".png", ".pdf", ".svg"

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0 … 1
};
// The text, frame and tick colour of every figure.
inline constexpr Rgb kInk{0.12, 0.12, 0.12};
// From the BGR bytes of plot_colours.h.
Rgb FromBgr(const unsigned char (&bgr)[3]);

struct Point2 {
  double x = 0, y = 0;
};
struct Box {
  double x = 0, y = 0, width = 0, height = 0;
  double right() const { return x + width; }
  double bottom() const { return y + height; }
};

enum class Align { kStart, kCentre, kEnd };

class Canvas {
 public:
  // A figure file of `width` × `height` points.
  Canvas(FigureFormat format, double width, double height, double pixels_per_point = 300.0 / 72.0);
  // An image of `width` × `height` pixels (one unit a pixel), white, for a video frame.
  static Canvas ForImage(int width, int height);
  ~Canvas();
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) = delete;
  Canvas(const Canvas&) = delete;

  double width() const { return width_; }
  double height() const { return height_; }

  void Polyline(const std::vector<Point2>& points, const Rgb& colour, double line_width, bool dashed = false);
  void Segment(Point2 a, Point2 b, const Rgb& colour, double line_width, bool dashed = false);
  void FillBox(const Box& box, const Rgb& colour);
  void StrokeBox(const Box& box, const Rgb& colour, double line_width);
  // Pango markup at `at`: horizontally by `h` (start = left edge), vertically by `v` (start =
  // top edge, centre = middle, end = baseline of the last line). `angle_deg` turns it
  // counter-clockwise about `at` (90 for a vertical axis label).
  void Text(const std::string& markup, Point2 at, double size, Align h = Align::kStart, Align v = Align::kEnd,
            const Rgb& colour = {0.12, 0.12, 0.12}, double angle_deg = 0.0);
  // The width and height the markup takes at `size` points.
  Point2 TextSize(const std::string& markup, double size);
  // White all over again, no clip: an image canvas drawn afresh every video frame.
  void Clear();
  // Limits drawing to `box` until PopClip.
  void PushClip(const Box& box);
  void PopClip();

  // Writes the figure to `path` through a partial file (a crash leaves no half-written figure
  // under its final name). Throws IoError naming the path.
  void Write(const std::string& path);
  // The image's pixels as BGR (ForImage canvases).
  cv::Mat ToBgr() const;

 private:
  struct Impl;
  Canvas(std::unique_ptr<Impl> impl, double width, double height);
  std::unique_ptr<Impl> impl_;
  double width_, height_;
};

// Escapes &, < and > for Pango markup (and for HTML/SVG text).
std::string EscapeMarkup(const std::string& text);

}  // namespace ppcbed
