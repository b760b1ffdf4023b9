// A PNG's pixels as an OpenCV BGR image, read by cairo (the library that wrote it): the tests
// then need no OpenCV image codecs, whose GDAL and 140 libraries cost every test process
// 0.17 s of loading. The figures are opaque, so cairo's premultiplied alpha changes nothing.
#pragma once

#include <cairo.h>

#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace ppcbed::testing {

// Empty when the file is missing or not a PNG.
inline cv::Mat ReadPng(const std::filesystem::path& path) {
  cairo_surface_t* surface = cairo_image_surface_create_from_png(path.c_str());
  cv::Mat bgr;
  if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS) {
    const cv::Mat bgrx(cairo_image_surface_get_height(surface), cairo_image_surface_get_width(surface), CV_8UC4,
                       cairo_image_surface_get_data(surface),
                       static_cast<size_t>(cairo_image_surface_get_stride(surface)));
    cv::cvtColor(bgrx, bgr, cv::COLOR_BGRA2BGR);
  }
  cairo_surface_destroy(surface);
  return bgr;
}

}  // namespace ppcbed::testing
