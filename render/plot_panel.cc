#include "plot_panel.h"

#include "io_error.h"
#include "number_format.h"
#include "output_file.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace ppcbed {

namespace {
const cv::Scalar kInk(30, 30, 30), kGrid(225, 225, 225);
}  // namespace

cv::Scalar Bgr(const unsigned char (&c)[3]) {
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

std::vector<double> PlotPanel::Ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  std::vector<double> ticks;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) {
    ticks.push_back(std::abs(v) < 1e-12 * span ? 0.0 : v);
  }
  return ticks;
}

std::string PlotPanel::Label(double x) { return FormatSignificant(x, 6, FormatDouble(x)); }

void WritePng(const std::string& path, const cv::Mat& image) {
  const std::filesystem::path final_path(path);
  const std::filesystem::path partial = final_path.parent_path() / (final_path.stem().string() + ".partial.png");
  if (!cv::imwrite(partial.string(), image)) throw IoError("cannot write '" + partial.string() + "'");
  CommitPartialFile(partial.string(), path);
}

PlotPanel::PlotPanel(cv::Mat* image, cv::Rect area, double t0, double t1, double lo, double hi,
                     const std::string& title, double scale, bool log, bool time_labels)
    : image_(image), area_(area), t0_(t0), t1_(t1), scale_(scale), log_(log), lo_(log ? std::log10(lo) : lo),
      hi_(log ? std::log10(hi) : hi) {
  const int right = area_.x + area_.width, bottom = area_.y + area_.height;
  std::vector<double> ticks;
  if (log_) {
    for (double d = std::ceil(lo_); d <= std::floor(hi_); ++d) ticks.push_back(std::pow(10.0, d));
  } else {
    ticks = Ticks(lo, hi);
  }
  const int grid = Thickness(2), text = Thickness(2);
  for (double tick : ticks) {
    const int y = Y(tick);
    cv::line(*image_, {area_.x, y}, {right, y}, kGrid, grid);
    const std::string label = Label(tick);
    Text(label, {area_.x - static_cast<int>(20 * scale_) - TextWidth(label, 1.1), y + static_cast<int>(12 * scale_)}, 1.1,
         text);
  }
  for (double tick : Ticks(t0, t1)) {
    const int x = X(tick);
    cv::line(*image_, {x, area_.y}, {x, bottom}, kGrid, grid);
    if (time_labels) {
      const std::string label = Label(tick);
      Text(label, {x - TextWidth(label, 1.1) / 2, bottom + static_cast<int>(45 * scale_)}, 1.1, text);
    }
  }
  cv::rectangle(*image_, area_, kInk, Thickness(2));
  // A title wider than the panel (narrow comparison columns) is set smaller to fit.
  const double title_size = std::min(1.3, 1.3 * area_.width / std::max(1, TextWidth(title, 1.3)));
  Text(title, {area_.x, area_.y - static_cast<int>(25 * scale_)}, title_size, text);
}

int PlotPanel::Thickness(double nominal) const { return std::max(1, static_cast<int>(std::lround(nominal * scale_))); }

int PlotPanel::X(double t) const {
  return area_.x + static_cast<int>(std::lround((t - t0_) / (t1_ - t0_) * area_.width));
}

int PlotPanel::Y(double v) const {
  const double mapped = log_ ? (v > 0 ? std::log10(v) : lo_) : v;
  const double clipped = std::clamp(mapped, lo_, hi_);
  return area_.y + area_.height - static_cast<int>(std::lround((clipped - lo_) / (hi_ - lo_) * area_.height));
}

void PlotPanel::Line(const std::vector<std::pair<double, double>>& points, const cv::Scalar& colour, int thickness,
                     double sign) {
  std::vector<cv::Point> run;
  auto flush = [&] {
    if (run.size() > 1) cv::polylines(*image_, run, false, colour, thickness, cv::LINE_AA);
    run.clear();
  };
  for (const auto& [t, v] : points) {
    const double value = sign * v;
    if (!std::isfinite(value)) {
      flush();
      continue;
    }
    const cv::Point p(X(t), Y(value));
    if (run.empty() || p != run.back()) run.push_back(p);
  }
  flush();
}

void PlotPanel::Line(const std::vector<double>& t, const std::vector<double>& v, const cv::Scalar& colour,
                     int thickness, double sign) {
  std::vector<std::pair<double, double>> points(t.size());
  for (size_t i = 0; i < t.size(); ++i) points[i] = {t[i], v[i]};
  Line(points, colour, thickness, sign);
}

void PlotPanel::VerticalLine(double t, const cv::Scalar& colour, int thickness) {
  const int x = X(t);
  cv::line(*image_, {x, area_.y}, {x, area_.y + area_.height}, colour, thickness);
}

void PlotPanel::Legend(const std::vector<std::pair<std::string, cv::Scalar>>& entries) {
  // Right-aligned in the panel's top right corner, on white so that lines under it do not
  // run through the text.
  const int gap = static_cast<int>(90 * scale_), sample = static_cast<int>(60 * scale_);
  const int right = area_.x + area_.width - static_cast<int>(20 * scale_);
  const int y = area_.y + static_cast<int>(40 * scale_);
  int x = right;
  for (const auto& entry : entries) x -= TextWidth(entry.first, 1.0) + gap;
  cv::rectangle(*image_, {x - static_cast<int>(15 * scale_), y - static_cast<int>(28 * scale_)},
                {right + static_cast<int>(10 * scale_), y + static_cast<int>(22 * scale_)}, cv::Scalar(255, 255, 255),
                cv::FILLED);
  for (const auto& [name, colour] : entries) {
    cv::line(*image_, {x, y}, {x + sample, y}, colour, Thickness(5), cv::LINE_AA);
    Text(name, {x + static_cast<int>(70 * scale_), y + static_cast<int>(10 * scale_)}, 1.0, Thickness(2));
    x += TextWidth(name, 1.0) + gap;
  }
}

void PlotPanel::Text(const std::string& text, cv::Point at, double size, int thickness) {
  cv::putText(*image_, text, at, cv::FONT_HERSHEY_SIMPLEX, size * scale_, kInk, thickness, cv::LINE_AA);
}

int PlotPanel::TextWidth(const std::string& text, double size) const {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, size * scale_, Thickness(2), &baseline).width;
}

}  // namespace ppcbed
