#include "trace_plot.h"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "plot_panel.h"
#include "summary_json.h"
#include "trace_reader.h"

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 2400, kPanelHeight = 520, kLeft = 200, kRight = 80, kTop = 170, kGap = 130;
const cv::Scalar kInk(30, 30, 30), kWhite(255, 255, 255);

// The plotting rectangle of panel `index` (stacked, one time axis).
cv::Rect PanelArea(int index) {
  return {kLeft, kTop + index * (kPanelHeight + kGap), kWidth - kLeft - kRight, kPanelHeight};
}

double MaxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) {
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  }
  return m;
}

}  // namespace

void PlotRun(const std::string& run_dir, const std::string& out_png) {
  const TraceTable trace((fs::path(run_dir) / "trace.csv").string());
  const Json summary = ReadJsonFile((fs::path(run_dir) / "summary.json").string());
  const auto column = [&](OutputRole role) -> const std::vector<double>& { return trace.Column(role); };
  const double u_max = summary["input_limit"].is_number() ? summary["input_limit"].get<double>() : INFINITY;
  // Hershey fonts are ASCII only.
  const std::string title = summary.value("controller", "?") + " | " +
                            fs::path(summary.value("scenario", "")).filename().string() + " | status " +
                            summary.value("status", "?");
  const std::vector<double>& t = column(OutputRole::kTime);
  const double t0 = t.front(), t1 = std::max(t.back(), t.front() + 1e-9);
  const bool has_funnel = trace.Has(OutputRole::kFunnel), has_delta = trace.Has(OutputRole::kDecayRate);
  const int panels = 2 + (has_delta ? 1 : 0) + (has_funnel ? 1 : 0);
  cv::Mat image(kTop + panels * (kPanelHeight + kGap), kWidth, CV_8UC3, kWhite);
  cv::putText(image, title, {kLeft, 70}, cv::FONT_HERSHEY_SIMPLEX, 1.6, kInk, 3, cv::LINE_AA);

  // Error in its funnel. P(0) = ∞: the axis is set by |e|, P is clipped above it.
  const double e_max = std::max(MaxAbs(column(OutputRole::kError)), 1e-9);
  const double y = 1.3 * e_max;
  std::string funnel_title = "tracking error e = x1 - yd [m]";
  if (has_funnel) {
    funnel_title += "  (P clipped at +-" + PlotPanel::Label(std::round(y * 1000) / 1000) + " m; P(0) is infinite)";
  }
  PlotPanel error(&image, PanelArea(0), t0, t1, -y, y, funnel_title, 1.0);
  std::vector<std::pair<std::string, cv::Scalar>> legend = {{"e", Bgr(PlotColours::kError)}};
  if (has_funnel) {
    error.Line(t, column(OutputRole::kFunnel), Bgr(PlotColours::kFunnel), 4);
    error.Line(t, column(OutputRole::kFunnel), Bgr(PlotColours::kFunnel), 4, -1.0);
    legend.push_back({"+-P", Bgr(PlotColours::kFunnel)});
  }
  if (trace.Has(OutputRole::kFunnelIndex)) {
    error.Line(t, column(OutputRole::kFunnelIndex), Bgr(PlotColours::kIndex), 3);
    error.Line(t, column(OutputRole::kFunnelIndex), Bgr(PlotColours::kIndex), 3, -1.0);
    legend.push_back({"+-p", Bgr(PlotColours::kIndex)});
  }
  error.Line(t, column(OutputRole::kError), Bgr(PlotColours::kError), 4);
  error.Legend(legend);

  int index = 1;
  if (has_funnel) {
    // The same on a log scale, where the funnel's convergence to Psi_inf stays visible.
    std::vector<double> abs_e = column(OutputRole::kError);
    double smallest = INFINITY;
    for (double& v : abs_e) {
      v = std::abs(v);
      if (v > 0) smallest = std::min(smallest, v);
    }
    const double lo = std::max(std::min(smallest, 0.1 * column(OutputRole::kFunnel).back()), 1e-12);
    PlotPanel log_panel(&image, PanelArea(index++), t0, t1, lo, y, "|e| and P on a log scale [m]", 1.0, true);
    log_panel.Line(t, column(OutputRole::kFunnel), Bgr(PlotColours::kFunnel), 4);
    if (trace.Has(OutputRole::kFunnelIndex)) log_panel.Line(t, column(OutputRole::kFunnelIndex), Bgr(PlotColours::kIndex), 3);
    log_panel.Line(t, abs_e, Bgr(PlotColours::kError), 3);
    std::vector<std::pair<std::string, cv::Scalar>> log_legend = {{"|e|", Bgr(PlotColours::kError)},
                                                                  {"P", Bgr(PlotColours::kFunnel)}};
    if (trace.Has(OutputRole::kFunnelIndex)) log_legend.push_back({"p", Bgr(PlotColours::kIndex)});
    log_panel.Legend(log_legend);
  }
  if (has_delta) {
    const double d_max = std::max(MaxAbs(column(OutputRole::kDecayRate)), 1e-9) * 1.15;
    PlotPanel delta(&image, PanelArea(index++), t0, t1, 0, d_max, "decay rate delta(t) [1/s]", 1.0);
    delta.Line(t, column(OutputRole::kDecayRate), Bgr(PlotColours::kDelta), 4);
    delta.Legend({{"delta", Bgr(PlotColours::kDelta)}});
  }

  // Inputs: the axis shows ±ū with room; a command beyond it is clipped and said so.
  const double v_max = MaxAbs(column(OutputRole::kCommand));
  const double limit = std::isfinite(u_max) ? 1.5 * u_max : 1.2 * std::max(v_max, 1e-9);
  std::string input_title = "commanded v and applied u [N]";
  if (v_max > limit) input_title += "  (|v| up to " + PlotPanel::Label(v_max) + " N, clipped)";
  PlotPanel input(&image, PanelArea(index), t0, t1, -limit, limit, input_title, 1.0);
  if (std::isfinite(u_max)) {
    const std::vector<double> bound(t.size(), u_max);
    input.Line(t, bound, Bgr(PlotColours::kLimit), 2);
    input.Line(t, bound, Bgr(PlotColours::kLimit), 2, -1.0);
  }
  input.Line(t, column(OutputRole::kCommand), Bgr(PlotColours::kCommand), 3);
  input.Line(t, column(OutputRole::kApplied), Bgr(PlotColours::kApplied), 4);
  input.Legend({{"v", Bgr(PlotColours::kCommand)}, {"u", Bgr(PlotColours::kApplied)}, {"+-u_max", Bgr(PlotColours::kLimit)}});
  cv::putText(image, "t [s]", {kWidth / 2, image.rows - 25}, cv::FONT_HERSHEY_SIMPLEX, 1.2, kInk, 2, cv::LINE_AA);
  WritePng(out_png, image);
}

}  // namespace ppcbed
