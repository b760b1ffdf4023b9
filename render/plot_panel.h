// One plot panel drawn with OpenCV: grid, round ticks, frame, title, legend, and series
// clipped to the axis (non-finite values break a line). The static PNG plots and the video's
// live plots both draw with it, so they look the same. `scale` sizes text and lines: 1 for
// the 2400 px publication plot, about 0.5 for a 1280 px video.
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <utility>
#include <vector>

namespace ppcbed {

cv::Scalar Bgr(const unsigned char (&c)[3]);

// Writes a PNG as "<stem>.partial.png", then renames it into place, so a crash never leaves a
// half-written plot under its final name. Throws std::runtime_error naming the path.
void WritePng(const std::string& path, const cv::Mat& image);

class PlotPanel {
 public:
  // `area`: the plotting rectangle inside `image` (labels go around it). `log`: a log10 value
  // axis from lo > 0 to hi, ticked at decades. `time_labels`: tick labels under the time axis.
  PlotPanel(cv::Mat* image, cv::Rect area, double t0, double t1, double lo, double hi, const std::string& title,
            double scale, bool log = false, bool time_labels = true);

  int X(double t) const;
  int Y(double v) const;
  // A series (x sign), clipped to the panel.
  void Line(const std::vector<double>& t, const std::vector<double>& v, const cv::Scalar& colour, int thickness,
            double sign = 1.0);
  // The same from (t, value) points.
  void Line(const std::vector<std::pair<double, double>>& points, const cv::Scalar& colour, int thickness,
            double sign = 1.0);
  void VerticalLine(double t, const cv::Scalar& colour, int thickness);
  void Legend(const std::vector<std::pair<std::string, cv::Scalar>>& entries);
  // Line thickness for a nominal thickness at scale 1.
  int Thickness(double nominal) const;

  static std::vector<double> Ticks(double lo, double hi);
  static std::string Label(double x);

 private:
  void Text(const std::string& text, cv::Point at, double size, int thickness);
  int TextWidth(const std::string& text, double size) const;

  cv::Mat* image_;
  cv::Rect area_;
  double t0_, t1_;
  double scale_;
  bool log_;
  double lo_, hi_;
};

}  // namespace ppcbed
