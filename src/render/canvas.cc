#include "render/canvas.h"

#include <cairo-pdf.h>
#include <cairo.h>
#include <opencv2/imgproc.hpp>
#include <pango/pangocairo.h>

#include <cmath>
#include <stdexcept>

#include "base/input_error.h"
#include "base/io_error.h"
#include "base/output_file.h"
#include "render/svg_writer.h"

namespace ppcbed {

FigureFormat ParseFigureFormat(const std::string& text, const std::string& flag) {
  if (text == "png") return FigureFormat::kPng;
  if (text == "pdf") return FigureFormat::kPdf;
  if (text == "svg") return FigureFormat::kSvg;
  throw InputError(flag + ": '" + text + "' is not a figure format (png, pdf or svg)");
}

std::string Extension(FigureFormat format) {
  switch (format) {
    case FigureFormat::kPng: return ".png";
    case FigureFormat::kPdf: return ".pdf";
    default: return ".svg";
  }
}

Rgb FromBgr(const unsigned char (&bgr)[3]) { return {bgr[2] / 255.0, bgr[1] / 255.0, bgr[0] / 255.0}; }

std::string EscapeMarkup(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

namespace {

// <sub> and <sup> as spans of explicit size and rise: Pango 1.50 sizes its own from the font's
// device-space metrics, which a scaled (PNG) canvas enlarges.
std::string ExplicitScripts(const std::string& markup, double size) {
  const std::string small = std::to_string(std::lround(0.72 * size * PANGO_SCALE));
  const std::string sub = "<span size=\"" + small + "\" rise=\"" + std::to_string(std::lround(-0.18 * size * PANGO_SCALE)) + "\">";
  const std::string sup = "<span size=\"" + small + "\" rise=\"" + std::to_string(std::lround(0.38 * size * PANGO_SCALE)) + "\">";
  std::string out;
  for (size_t i = 0; i < markup.size();) {
    if (markup.compare(i, 5, "<sub>") == 0) {
      out += sub;
      i += 5;
    } else if (markup.compare(i, 5, "<sup>") == 0) {
      out += sup;
      i += 5;
    } else if (markup.compare(i, 6, "</sub>") == 0 || markup.compare(i, 6, "</sup>") == 0) {
      out += "</span>";
      i += 6;
    } else {
      out += markup[i++];
    }
  }
  return out;
}

}  // namespace

struct Canvas::Impl {
  FigureFormat format = FigureFormat::kPng;
  bool image_only = false;
  std::string bytes;  // what a vector surface has written so far
  // SVG: written by SvgWriter; cairo (on a 1 × 1 image) only measures its text.
  std::unique_ptr<SvgWriter> svg;
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  PangoLayout* layout = nullptr;

  ~Impl() {
    if (layout) g_object_unref(layout);
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }

  static cairo_status_t Append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<Impl*>(closure)->bytes.append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  }

  void Start(double scale) {
    cr = cairo_create(surface);
    cairo_scale(cr, scale, scale);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    layout = pango_cairo_create_layout(cr);
    // 72 dpi: one point of text is one unit of the canvas (the default 96 would enlarge it).
    pango_cairo_context_set_resolution(pango_layout_get_context(layout), 72.0);
    pango_layout_context_changed(layout);
  }

  void SetColour(const Rgb& c) const { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

  void SetMarkup(const std::string& markup, double size) const {
    PangoFontDescription* font = pango_font_description_from_string("DejaVu Sans");
    pango_font_description_set_size(font, static_cast<int>(std::lround(size * PANGO_SCALE)));
    pango_layout_set_font_description(layout, font);
    pango_font_description_free(font);
    pango_layout_set_markup(layout, ExplicitScripts(markup, size).c_str(), -1);
  }
};

Canvas::Canvas(std::unique_ptr<Impl> impl, double width, double height)
    : impl_(std::move(impl)), width_(width), height_(height) {}

Canvas::Canvas(FigureFormat format, double width, double height, double pixels_per_point)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  impl_->format = format;
  double scale = 1.0;
  switch (format) {
    case FigureFormat::kPng:
      scale = pixels_per_point;
      impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(std::lround(width * scale)),
                                                  static_cast<int>(std::lround(height * scale)));
      break;
    case FigureFormat::kPdf:
      impl_->surface = cairo_pdf_surface_create_for_stream(&Impl::Append, impl_.get(), width, height);
      break;
    case FigureFormat::kSvg:
      impl_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
      impl_->svg = std::make_unique<SvgWriter>(width, height);
      break;
  }
  if (cairo_surface_status(impl_->surface) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("cairo cannot create the figure: ") +
                             cairo_status_to_string(cairo_surface_status(impl_->surface)));
  }
  impl_->Start(scale);
}

Canvas Canvas::ForImage(int width, int height) {
  auto impl = std::make_unique<Impl>();
  impl->image_only = true;
  impl->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  impl->Start(1.0);
  return Canvas(std::move(impl), width, height);
}

Canvas::~Canvas() = default;
Canvas::Canvas(Canvas&&) noexcept = default;

void Canvas::Polyline(const std::vector<Point2>& points, const Rgb& colour, double line_width, bool dashed) {
  if (points.size() < 2) return;
  if (impl_->svg) return impl_->svg->Polyline(points, colour, line_width, dashed);
  cairo_t* cr = impl_->cr;
  cairo_new_path(cr);
  cairo_move_to(cr, points[0].x, points[0].y);
  for (size_t i = 1; i < points.size(); ++i) cairo_line_to(cr, points[i].x, points[i].y);
  impl_->SetColour(colour);
  cairo_set_line_width(cr, line_width);
  const double dash[2] = {3 * line_width, 2.5 * line_width};
  cairo_set_dash(cr, dash, dashed ? 2 : 0, 0);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

void Canvas::Segment(Point2 a, Point2 b, const Rgb& colour, double line_width, bool dashed) {
  if (impl_->svg) return impl_->svg->Segment(a, b, colour, line_width, dashed);
  Polyline({a, b}, colour, line_width, dashed);
}

void Canvas::FillBox(const Box& box, const Rgb& colour) {
  if (impl_->svg) return impl_->svg->Rect(box, &colour, nullptr, 0);
  cairo_new_path(impl_->cr);
  cairo_rectangle(impl_->cr, box.x, box.y, box.width, box.height);
  impl_->SetColour(colour);
  cairo_fill(impl_->cr);
}

void Canvas::StrokeBox(const Box& box, const Rgb& colour, double line_width) {
  if (impl_->svg) return impl_->svg->Rect(box, nullptr, &colour, line_width);
  cairo_new_path(impl_->cr);
  cairo_rectangle(impl_->cr, box.x, box.y, box.width, box.height);
  impl_->SetColour(colour);
  cairo_set_line_width(impl_->cr, line_width);
  cairo_stroke(impl_->cr);
}

Point2 Canvas::TextSize(const std::string& markup, double size) {
  impl_->SetMarkup(markup, size);
  PangoRectangle logical;
  pango_layout_get_extents(impl_->layout, nullptr, &logical);
  return {static_cast<double>(logical.width) / PANGO_SCALE, static_cast<double>(logical.height) / PANGO_SCALE};
}

void Canvas::Text(const std::string& markup, Point2 at, double size, Align h, Align v, const Rgb& colour,
                  double angle_deg) {
  impl_->SetMarkup(markup, size);
  PangoRectangle logical;
  pango_layout_get_extents(impl_->layout, nullptr, &logical);
  const double w = static_cast<double>(logical.width) / PANGO_SCALE;
  const double height = static_cast<double>(logical.height) / PANGO_SCALE;
  const double baseline = static_cast<double>(pango_layout_get_baseline(impl_->layout)) / PANGO_SCALE;
  const double dx = h == Align::kStart ? 0 : h == Align::kCentre ? -w / 2 : -w;
  const double dy = v == Align::kStart ? 0 : v == Align::kCentre ? -height / 2 : -baseline;
  if (impl_->svg) {
    // The baseline's left end before the turn about `at`, as cairo places it below.
    return impl_->svg->Text(markup, {at.x + dx, at.y + dy + baseline}, size, colour, angle_deg, at);
  }
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_translate(cr, at.x, at.y);
  cairo_rotate(cr, -angle_deg * M_PI / 180.0);
  cairo_move_to(cr, dx, dy);
  impl_->SetColour(colour);
  pango_cairo_update_layout(cr, impl_->layout);
  pango_cairo_show_layout(cr, impl_->layout);
  cairo_restore(cr);
}

void Canvas::Clear() {
  if (impl_->svg) throw std::logic_error("an SVG canvas cannot be cleared");
  cairo_reset_clip(impl_->cr);
  cairo_set_source_rgb(impl_->cr, 1, 1, 1);
  cairo_paint(impl_->cr);
}

void Canvas::PushClip(const Box& box) {
  if (impl_->svg) return impl_->svg->PushClip(box);
  cairo_save(impl_->cr);
  cairo_new_path(impl_->cr);
  cairo_rectangle(impl_->cr, box.x, box.y, box.width, box.height);
  cairo_clip(impl_->cr);
}

void Canvas::PopClip() {
  if (impl_->svg) return impl_->svg->PopClip();
  cairo_restore(impl_->cr);
}

void Canvas::Write(const std::string& path) {
  if (impl_->image_only) throw std::logic_error("an image canvas has no file format");
  cairo_surface_t* surface = impl_->surface;
  if (impl_->svg) {
    impl_->bytes = impl_->svg->Finish();
  } else if (impl_->format == FigureFormat::kPng) {
    cairo_surface_flush(surface);
    impl_->bytes.clear();
    if (cairo_surface_write_to_png_stream(surface, &Impl::Append, impl_.get()) != CAIRO_STATUS_SUCCESS) {
      throw IoError("cannot encode the PNG for '" + path + "'");
    }
  } else {
    // A vector surface writes its bytes when finished; it cannot be drawn on afterwards.
    cairo_surface_finish(surface);
    if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
      throw IoError("cannot encode '" + path + "': " + cairo_status_to_string(cairo_surface_status(surface)));
    }
  }
  WriteFileAtomically(path, impl_->bytes);
}

cv::Mat Canvas::ToBgr() const {
  cairo_surface_t* surface = impl_->surface;
  cairo_surface_flush(surface);
  const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
  // RGB24 keeps each pixel as a 32-bit native-endian 0xXXRRGGBB: bytes B, G, R, X here.
  const cv::Mat bgrx(h, w, CV_8UC4, cairo_image_surface_get_data(surface),
                     static_cast<size_t>(cairo_image_surface_get_stride(surface)));
  cv::Mat bgr;
  cv::cvtColor(bgrx, bgr, cv::COLOR_BGRA2BGR);
  return bgr;
}

}  // namespace ppcbed
