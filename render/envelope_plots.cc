#include "envelope_plots.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "plot_colours.h"
#include "plot_panel.h"

namespace ppcbed {

namespace {

constexpr int kBuckets = 640;  // about one a pixel of a 1280 px wide panel, two points each

std::vector<std::pair<double, double>> Points(const MinMaxDecimator& d) {
  std::vector<std::pair<double, double>> out;
  d.ForEach([&](const std::pair<double, double>& point) { out.push_back(point); });
  return out;
}

std::string Format(const char* format, double value) {
  char buffer[128];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

}  // namespace

double NiceCeil(double x) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 4.0, 5.0}) {
    if (m * magnitude >= x * (1 - 1e-12)) return m * magnitude;
  }
  return 10 * magnitude;
}

EnvelopePlots::EnvelopePlots(double t_end, double input_limit, bool has_funnel, bool has_index, bool has_delta)
    : t_end_(t_end), input_limit_(input_limit), has_funnel_(has_funnel), has_index_(has_index), has_delta_(has_delta),
      e_(0, t_end, kBuckets), P_(0, t_end, kBuckets), p_(0, t_end, kBuckets), delta_(0, t_end, kBuckets),
      v_(0, t_end, kBuckets), u_(0, t_end, kBuckets) {}

void EnvelopePlots::Add(const VideoSample& s) {
  e_.Add(s.t, s.e);
  if (std::isfinite(s.e)) max_abs_e_ = std::max(max_abs_e_, std::abs(s.e));
  if (has_funnel_) P_.Add(s.t, s.P);
  if (has_index_) p_.Add(s.t, s.p);
  if (has_delta_) {
    delta_.Add(s.t, s.delta);
    if (std::isfinite(s.delta)) max_delta_ = std::max(max_delta_, s.delta);
  }
  v_.Add(s.t, s.v);
  u_.Add(s.t, s.u);
  if (std::isfinite(s.v)) max_abs_v_ = std::max(max_abs_v_, std::abs(s.v));
}

std::vector<EnvelopePlots::PanelFrame> EnvelopePlots::Draw(cv::Mat* canvas, const cv::Rect& area, double t_now,
                                                            double scale) const {
  (*canvas)(area).setTo(cv::Scalar(255, 255, 255));
  // Panel slots top to bottom; in each, room for the title above and tick labels left (and
  // below the last one).
  const std::vector<double> shares = has_delta_ ? std::vector<double>{0.42, 0.24, 0.34} : std::vector<double>{0.55, 0.45};
  const int left = static_cast<int>(std::lround(130 * scale)), right = static_cast<int>(std::lround(30 * scale));
  const int title = static_cast<int>(std::lround(55 * scale)), labels = static_cast<int>(std::lround(60 * scale));
  std::vector<cv::Rect> slots;
  int top = area.y;
  for (size_t i = 0; i < shares.size(); ++i) {
    const int height = i + 1 == shares.size() ? area.y + area.height - top
                                              : static_cast<int>(std::lround(shares[i] * area.height));
    const int bottom_margin = i + 1 == shares.size() ? labels : static_cast<int>(std::lround(12 * scale));
    slots.push_back({area.x + left, top + title, area.width - left - right, std::max(1, height - title - bottom_margin)});
    top += height;
  }
  const cv::Scalar cursor = Bgr(PlotColours::kCursor);
  size_t slot = 0;
  std::vector<PanelFrame> frames;

  // Error in its funnel.
  const double y = NiceCeil(1.3 * std::max(max_abs_e_, 1e-9));
  // Titles stay short: a comparison column is 640 px wide.
  std::string funnel_title = "error e = x1 - yd [m]";
  if (has_funnel_) funnel_title += "   P clipped at +-" + PlotPanel::Label(y) + " (P(0) = inf)";
  frames.push_back({slots[slot], -y, y});
  PlotPanel funnel(canvas, slots[slot++], 0, t_end_, -y, y, funnel_title, scale, false, false);
  std::vector<std::pair<std::string, cv::Scalar>> legend = {{"e", Bgr(PlotColours::kError)}};
  if (has_funnel_) {
    const auto points = Points(P_);
    funnel.Line(points, Bgr(PlotColours::kFunnel), funnel.Thickness(4));
    funnel.Line(points, Bgr(PlotColours::kFunnel), funnel.Thickness(4), -1.0);
    legend.push_back({"+-P", Bgr(PlotColours::kFunnel)});
  }
  if (has_index_) {
    const auto points = Points(p_);
    funnel.Line(points, Bgr(PlotColours::kIndex), funnel.Thickness(3));
    funnel.Line(points, Bgr(PlotColours::kIndex), funnel.Thickness(3), -1.0);
    legend.push_back({"+-p", Bgr(PlotColours::kIndex)});
  }
  funnel.Line(Points(e_), Bgr(PlotColours::kError), funnel.Thickness(4));
  funnel.VerticalLine(t_now, cursor, funnel.Thickness(2));
  funnel.Legend(legend);

  if (has_delta_) {
    const double delta_max = NiceCeil(1.15 * std::max(max_delta_, 1e-9));
    frames.push_back({slots[slot], 0, delta_max});
    PlotPanel decay(canvas, slots[slot++], 0, t_end_, 0, delta_max, "decay rate delta [1/s]", scale, false, false);
    decay.Line(Points(delta_), Bgr(PlotColours::kDelta), decay.Thickness(4));
    decay.VerticalLine(t_now, cursor, decay.Thickness(2));
    decay.Legend({{"delta", Bgr(PlotColours::kDelta)}});
  }

  const bool limited = std::isfinite(input_limit_);
  const double limit = limited ? 1.5 * input_limit_ : NiceCeil(1.2 * std::max(max_abs_v_, 1e-9));
  std::string input_title = "inputs v (commanded), u (applied) [N]";
  if (max_abs_v_ > limit) input_title = Format("inputs v, u [N]   (|v| up to %.3g N, clipped)", max_abs_v_);
  frames.push_back({slots[slot], -limit, limit});
  PlotPanel input(canvas, slots[slot], 0, t_end_, -limit, limit, input_title, scale, false, true);
  std::vector<std::pair<std::string, cv::Scalar>> input_legend = {{"v", Bgr(PlotColours::kCommand)},
                                                                  {"u", Bgr(PlotColours::kApplied)}};
  if (limited) {
    const std::vector<std::pair<double, double>> bound = {{0, input_limit_}, {t_end_, input_limit_}};
    input.Line(bound, Bgr(PlotColours::kLimit), input.Thickness(2));
    input.Line(bound, Bgr(PlotColours::kLimit), input.Thickness(2), -1.0);
    input_legend.push_back({"+-u_max", Bgr(PlotColours::kLimit)});
  }
  input.Line(Points(v_), Bgr(PlotColours::kCommand), input.Thickness(3));
  input.Line(Points(u_), Bgr(PlotColours::kApplied), input.Thickness(4));
  input.VerticalLine(t_now, cursor, input.Thickness(2));
  input.Legend(input_legend);
  const cv::Rect& last = slots[slot];
  // The time axis' name sits left of its tick labels, under the value labels.
  cv::putText(*canvas, "t [s]", {area.x + static_cast<int>(std::lround(10 * scale)),
                                 last.y + last.height + static_cast<int>(std::lround(45 * scale))},
              cv::FONT_HERSHEY_SIMPLEX, 1.1 * scale, cv::Scalar(30, 30, 30), std::max(1, static_cast<int>(2 * scale)),
              cv::LINE_AA);
  return frames;
}

}  // namespace ppcbed
