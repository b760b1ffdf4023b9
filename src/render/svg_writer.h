// The SVG backend of Canvas (render/canvas.h), written by hand rather than by cairo: cairo's
// SVG surface turns text into glyph outlines, and a figure's SVG should keep its text as text
// (searchable, editable in Inkscape, checked by the tests). Every series is one <polyline>,
// grid and axis lines are <line>, boxes <rect>; text is <text> in DejaVu Sans with <tspan>s
// for italic, bold, sub- and superscripts, placed where Pango measured it.
#pragma once

#include <string>
#include <vector>

namespace ppcbed {

struct Rgb;
struct Point2;
struct Box;

class SvgWriter {
 public:
  SvgWriter(double width, double height);

  void Polyline(const std::vector<Point2>& points, const Rgb& colour, double width, bool dashed);
  void Segment(const Point2& a, const Point2& b, const Rgb& colour, double width, bool dashed);
  void Rect(const Box& box, const Rgb* fill, const Rgb* stroke, double stroke_width);
  // `markup` (Pango's <i>, <b>, <sub>, <sup>) with its baseline's left end at `at`, turned
  // counter-clockwise by `angle_deg` about `pivot`.
  void Text(const std::string& markup, const Point2& at, double size, const Rgb& colour, double angle_deg,
            const Point2& pivot);
  void PushClip(const Box& box);
  void PopClip();
  // The finished document.
  std::string Finish();

 private:
  std::string body_;
  double width_, height_;
  int clips_ = 0, open_groups_ = 0;
};

}  // namespace ppcbed
