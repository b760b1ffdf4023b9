#include "trace_plot.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 2400, kPanelHeight = 520, kLeft = 200, kRight = 80, kTop = 170, kGap = 130;
const cv::Scalar kInk(30, 30, 30), kGrid(225, 225, 225), kWhite(255, 255, 255);

cv::Scalar Colour(const unsigned char (&c)[3]) { return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])}; }

std::map<std::string, std::vector<double>> ReadTrace(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) names.push_back(cell);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream rs(line);
    size_t i = 0;
    for (std::string cell; std::getline(rs, cell, ',') && i < names.size(); ++i) {
      columns[names[i]].push_back(std::strtod(cell.c_str(), nullptr));
    }
  }
  if (columns["t"].empty()) throw std::runtime_error("'" + path.string() + "' has no rows to plot");
  return columns;
}

// About five round tick values covering [lo, hi].
std::vector<double> Ticks(double lo, double hi) {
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
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) ticks.push_back(std::abs(v) < 1e-12 * span ? 0.0 : v);
  return ticks;
}

std::string Label(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", x);
  return buffer;
}

class Panel {
 public:
  // `log`: a log10 value axis from lo > 0 to hi, ticked at decades.
  Panel(cv::Mat* image, int index, double t0, double t1, double lo, double hi, const std::string& title,
        bool log = false)
      : image_(image), top_(kTop + index * (kPanelHeight + kGap)), t0_(t0), t1_(t1), log_(log),
        lo_(log ? std::log10(lo) : lo), hi_(log ? std::log10(hi) : hi) {
    const int right = kWidth - kRight;
    std::vector<double> ticks;
    if (log_) {
      for (double d = std::ceil(lo_); d <= std::floor(hi_); ++d) ticks.push_back(std::pow(10.0, d));
    } else {
      ticks = Ticks(lo, hi);
    }
    for (double tick : ticks) {
      const int y = Y(tick);
      cv::line(*image_, {kLeft, y}, {right, y}, kGrid, 2);
      Text(Label(tick), {kLeft - 20 - TextWidth(Label(tick), 1.1), y + 12}, 1.1);
    }
    for (double tick : Ticks(t0, t1)) {
      const int x = X(tick);
      cv::line(*image_, {x, top_}, {x, top_ + kPanelHeight}, kGrid, 2);
      Text(Label(tick), {x - TextWidth(Label(tick), 1.1) / 2, top_ + kPanelHeight + 45}, 1.1);
    }
    cv::rectangle(*image_, {kLeft, top_}, {right, top_ + kPanelHeight}, kInk, 2);
    Text(title, {kLeft, top_ - 25}, 1.3, 2);
  }

  int X(double t) const { return kLeft + static_cast<int>(std::lround((t - t0_) / (t1_ - t0_) * (kWidth - kLeft - kRight))); }
  int Y(double v) const {
    const double mapped = log_ ? (v > 0 ? std::log10(v) : lo_) : v;
    const double clipped = std::clamp(mapped, lo_, hi_);
    return top_ + kPanelHeight - static_cast<int>(std::lround((clipped - lo_) / (hi_ - lo_) * kPanelHeight));
  }

  // A series, clipped to the panel; non-finite values break the line.
  void Line(const std::vector<double>& t, const std::vector<double>& v, const cv::Scalar& colour, int thickness = 3,
            double sign = 1.0) {
    std::vector<cv::Point> run;
    auto flush = [&] {
      if (run.size() > 1) cv::polylines(*image_, run, false, colour, thickness, cv::LINE_AA);
      run.clear();
    };
    for (size_t i = 0; i < t.size(); ++i) {
      const double value = sign * v[i];
      if (!std::isfinite(value)) {
        flush();
        continue;
      }
      const cv::Point p(X(t[i]), Y(value));
      if (run.empty() || p != run.back()) run.push_back(p);
    }
    flush();
  }

  void Legend(const std::vector<std::pair<std::string, cv::Scalar>>& entries) {
    int x = kWidth - kRight - 20;
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
      x -= TextWidth(it->first, 1.0) + 90;
      cv::line(*image_, {x, top_ + 40}, {x + 60, top_ + 40}, it->second, 5, cv::LINE_AA);
      Text(it->first, {x + 70, top_ + 50}, 1.0);
    }
  }

 private:
  void Text(const std::string& text, cv::Point at, double scale, int thickness = 2) {
    cv::putText(*image_, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kInk, thickness, cv::LINE_AA);
  }
  static int TextWidth(const std::string& text, double scale) {
    int baseline = 0;
    return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 2, &baseline).width;
  }

  cv::Mat* image_;
  int top_;
  double t0_, t1_;
  bool log_;
  double lo_, hi_;
};

double MaxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) {
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  }
  return m;
}

}  // namespace

void PlotRun(const std::string& run_dir, const std::string& out_png) {
  auto columns = ReadTrace(fs::path(run_dir) / "trace.csv");
  std::ifstream summary_in(fs::path(run_dir) / "summary.json");
  if (!summary_in) throw std::runtime_error("no summary.json in '" + run_dir + "'");
  const nlohmann::json summary = nlohmann::json::parse(summary_in);
  const double u_max = summary["input_limit"].is_number() ? summary["input_limit"].get<double>() : INFINITY;
  // Hershey fonts are ASCII only.
  const std::string title = summary.value("controller", "?") + " | " +
                            fs::path(summary.value("scenario", "")).filename().string() + " | status " +
                            summary.value("status", "?");
  const std::vector<double>& t = columns["t"];
  const double t0 = t.front(), t1 = std::max(t.back(), t.front() + 1e-9);
  const bool has_funnel = columns.count("P") > 0, has_delta = columns.count("delta") > 0;
  const int panels = 2 + (has_delta ? 1 : 0) + (has_funnel ? 1 : 0);
  cv::Mat image(kTop + panels * (kPanelHeight + kGap), kWidth, CV_8UC3, kWhite);
  cv::putText(image, title, {kLeft, 70}, cv::FONT_HERSHEY_SIMPLEX, 1.6, kInk, 3, cv::LINE_AA);

  // Error in its funnel. P(0) = ∞: the axis is set by |e|, P is clipped above it.
  const double e_max = std::max(MaxAbs(columns["e"]), 1e-9);
  const double y = 1.3 * e_max;
  std::string funnel_title = "tracking error e = x1 - yd [m]";
  if (has_funnel) funnel_title += "  (P clipped at +-" + Label(std::round(y * 1000) / 1000) + " m; P(0) is infinite)";
  Panel error(&image, 0, t0, t1, -y, y, funnel_title);
  std::vector<std::pair<std::string, cv::Scalar>> legend = {{"e", Colour(PlotColours::kError)}};
  if (has_funnel) {
    error.Line(t, columns["P"], Colour(PlotColours::kFunnel), 4);
    error.Line(t, columns["P"], Colour(PlotColours::kFunnel), 4, -1.0);
    legend.push_back({"+-P", Colour(PlotColours::kFunnel)});
  }
  if (columns.count("p") > 0) {
    error.Line(t, columns["p"], Colour(PlotColours::kIndex), 3);
    error.Line(t, columns["p"], Colour(PlotColours::kIndex), 3, -1.0);
    legend.push_back({"+-p", Colour(PlotColours::kIndex)});
  }
  error.Line(t, columns["e"], Colour(PlotColours::kError), 4);
  error.Legend(legend);

  int index = 1;
  if (has_funnel) {
    // The same on a log scale, where the funnel's convergence to Psi_inf stays visible.
    std::vector<double> abs_e = columns["e"];
    double smallest = INFINITY;
    for (double& v : abs_e) {
      v = std::abs(v);
      if (v > 0) smallest = std::min(smallest, v);
    }
    const double lo = std::max(std::min(smallest, 0.1 * columns["P"].back()), 1e-12);
    Panel log_panel(&image, index++, t0, t1, lo, y, "|e| and P on a log scale [m]", true);
    log_panel.Line(t, columns["P"], Colour(PlotColours::kFunnel), 4);
    if (columns.count("p") > 0) log_panel.Line(t, columns["p"], Colour(PlotColours::kIndex), 3);
    log_panel.Line(t, abs_e, Colour(PlotColours::kError), 3);
    std::vector<std::pair<std::string, cv::Scalar>> log_legend = {{"|e|", Colour(PlotColours::kError)},
                                                                  {"P", Colour(PlotColours::kFunnel)}};
    if (columns.count("p") > 0) log_legend.push_back({"p", Colour(PlotColours::kIndex)});
    log_panel.Legend(log_legend);
  }
  if (has_delta) {
    const double d_max = std::max(MaxAbs(columns["delta"]), 1e-9) * 1.15;
    Panel delta(&image, index++, t0, t1, 0, d_max, "decay rate delta(t) [1/s]");
    delta.Line(t, columns["delta"], Colour(PlotColours::kDelta), 4);
    delta.Legend({{"delta", Colour(PlotColours::kDelta)}});
  }

  // Inputs: the axis shows ±ū with room; a command beyond it is clipped and said so.
  const double v_max = MaxAbs(columns["v"]);
  const double limit = std::isfinite(u_max) ? 1.5 * u_max : 1.2 * std::max(v_max, 1e-9);
  std::string input_title = "commanded v and applied u [N]";
  if (v_max > limit) input_title += "  (|v| up to " + Label(v_max) + " N, clipped)";
  Panel input(&image, index, t0, t1, -limit, limit, input_title);
  if (std::isfinite(u_max)) {
    const std::vector<double> bound(t.size(), u_max);
    input.Line(t, bound, kInk, 2);
    input.Line(t, bound, kInk, 2, -1.0);
  }
  input.Line(t, columns["v"], Colour(PlotColours::kCommand), 3);
  input.Line(t, columns["u"], Colour(PlotColours::kApplied), 4);
  input.Legend({{"v", Colour(PlotColours::kCommand)}, {"u", Colour(PlotColours::kApplied)}, {"+-u_max", kInk}});
  cv::putText(image, "t [s]", {kWidth / 2, image.rows - 25}, cv::FONT_HERSHEY_SIMPLEX, 1.2, kInk, 2, cv::LINE_AA);
  if (!cv::imwrite(out_png, image)) throw std::runtime_error("cannot write '" + out_png + "'");
}

}  // namespace ppcbed
