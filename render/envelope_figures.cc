#include "envelope_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "plot_colours.h"

namespace ppcbed {

namespace {

constexpr int kBuckets = 480;  // ≤ 960 points a line, under mjMAXLINEPNT = 1000
static_assert(2 * kBuckets <= mjMAXLINEPNT);

void SetColour(float rgb[3], const unsigned char* bgr) {
  rgb[0] = bgr[2] / 255.0f;
  rgb[1] = bgr[1] / 255.0f;
  rgb[2] = bgr[0] / 255.0f;
}

// `bottom`: the lowest figure of a column carries the time axis label.
std::unique_ptr<mjvFigure> MakeFigure(double t_end, const char* title, bool bottom) {
  auto figure = std::make_unique<mjvFigure>();
  mjv_defaultFigure(figure.get());
  const float white[4] = {1, 1, 1, 1}, pane[4] = {0.97f, 0.97f, 0.97f, 1}, legend[4] = {1, 1, 1, 0.85f};
  std::memcpy(figure->figurergba, white, sizeof(white));
  std::memcpy(figure->panergba, pane, sizeof(pane));
  std::memcpy(figure->legendrgba, legend, sizeof(legend));
  const float text[3] = {0.1f, 0.1f, 0.1f}, grid[3] = {0.8f, 0.8f, 0.8f};
  std::memcpy(figure->textrgb, text, sizeof(text));
  std::memcpy(figure->gridrgb, grid, sizeof(grid));
  figure->flg_legend = 1;
  figure->flg_extend = 0;
  figure->flg_selection = 0;  // the cursor is drawn as a line: MuJoCo's selection line is white
  figure->linewidth = 2.0f;
  figure->gridwidth = 1.0f;
  figure->range[0][0] = 0;
  figure->range[0][1] = static_cast<float>(t_end);
  // Time ticks on a round step: 1, 2 or 5 × 10^k, about five of them.
  const double raw = t_end / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * magnitude;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  const double ticks = t_end / step;
  figure->gridsize[0] = std::abs(ticks - std::round(ticks)) < 1e-6 ? static_cast<int>(std::round(ticks)) + 1 : 6;
  figure->gridsize[1] = 5;
  std::snprintf(figure->xformat, sizeof(figure->xformat), "%s", "%.3g");
  std::snprintf(figure->yformat, sizeof(figure->yformat), "%s", "%.3g");
  std::snprintf(figure->minwidth, sizeof(figure->minwidth), "%s", "-0.000");
  std::snprintf(figure->xlabel, sizeof(figure->xlabel), "%s", bottom ? "t [s]" : "");
  std::snprintf(figure->title, sizeof(figure->title), "%s", title);
  return figure;
}

}  // namespace

double NiceCeil(double x) {
  const double magnitude = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 4.0, 5.0}) {
    if (m * magnitude >= x * (1 - 1e-12)) return m * magnitude;
  }
  return 10 * magnitude;
}

EnvelopeFigures::EnvelopeFigures(double t_end, double input_limit, bool has_funnel, bool has_index, bool has_delta)
    : t_end_(t_end), input_limit_(input_limit), has_funnel_(has_funnel), has_index_(has_index), has_delta_(has_delta),
      e_{"e", PlotColours::kError, {0, t_end, kBuckets}, false},
      P_{"P", PlotColours::kFunnel, {0, t_end, kBuckets}, true},
      p_{"p", PlotColours::kIndex, {0, t_end, kBuckets}, true},
      delta_{"delta", PlotColours::kDelta, {0, t_end, kBuckets}, false},
      v_{"v", PlotColours::kCommand, {0, t_end, kBuckets}, false},
      u_{"u", PlotColours::kApplied, {0, t_end, kBuckets}, false},
      funnel_(MakeFigure(t_end, "", false)),
      decay_(has_delta ? MakeFigure(t_end, "decay rate delta [1/s]", false) : nullptr),
      input_(MakeFigure(t_end, "", true)) {}

void EnvelopeFigures::Add(const VideoSample& s) {
  e_.data.Add(s.t, s.e);
  if (std::isfinite(s.e)) max_abs_e_ = std::max(max_abs_e_, std::abs(s.e));
  if (has_funnel_) P_.data.Add(s.t, s.P);
  if (has_index_) p_.data.Add(s.t, s.p);
  if (has_delta_) {
    delta_.data.Add(s.t, s.delta);
    if (std::isfinite(s.delta)) max_delta_ = std::max(max_delta_, s.delta);
  }
  v_.data.Add(s.t, s.v);
  u_.data.Add(s.t, s.u);
  if (std::isfinite(s.v)) max_abs_v_ = std::max(max_abs_v_, std::abs(s.v));
}

int EnvelopeFigures::Fill(mjvFigure* figure, const std::vector<const Line*>& lines, double lo, double hi,
                          double t_now) const {
  figure->range[1][0] = static_cast<float>(lo);
  figure->range[1][1] = static_cast<float>(hi);
  int index = 0;
  auto segment = [&](double t0, double y0, double t1, double y1, const unsigned char* bgr, const char* name) {
    float* out = figure->linedata[index];
    out[0] = static_cast<float>(t0);
    out[1] = static_cast<float>(y0);
    out[2] = static_cast<float>(t1);
    out[3] = static_cast<float>(y1);
    figure->linepnt[index] = 2;
    SetColour(figure->linergb[index], bgr);
    std::snprintf(figure->linename[index], sizeof(figure->linename[index]), "%s", name);
    ++index;
  };
  for (const Line* line : lines) {
    for (double sign : {1.0, -1.0}) {
      if (sign < 0 && !line->mirrored) continue;
      float* out = figure->linedata[index];
      int n = 0;
      line->data.ForEach([&](const std::pair<double, double>& point) {
        out[2 * n] = static_cast<float>(point.first);
        // Clipped to the axis: MuJoCo's figure would draw outside its pane.
        out[2 * n + 1] = static_cast<float>(std::clamp(sign * point.second, lo, hi));
        ++n;
      });
      figure->linepnt[index] = n;
      SetColour(figure->linergb[index], line->bgr);
      // One legend entry per ± pair.
      std::snprintf(figure->linename[index], sizeof(figure->linename[index]), "%s%s",
                    line->mirrored ? "+-" : "", sign < 0 ? "" : line->name);
      if (sign < 0) figure->linename[index][0] = '\0';
      ++index;
    }
  }
  if (std::isfinite(input_limit_) && figure == input_.get()) {
    segment(0, input_limit_, t_end_, input_limit_, PlotColours::kLimit, "+-u_max");
    segment(0, -input_limit_, t_end_, -input_limit_, PlotColours::kLimit, "");
  }
  segment(t_now, lo, t_now, hi, PlotColours::kCursor, "");
  for (int i = index; i < mjMAXLINE; ++i) figure->linepnt[i] = 0;
  return index;
}

void EnvelopeFigures::Update(double t_now) {
  // Funnel: e, then ±P, ±p.
  const double y = NiceCeil(1.3 * std::max(max_abs_e_, 1e-9));
  std::vector<const Line*> funnel_lines = {&e_};
  if (has_funnel_) funnel_lines.push_back(&P_);
  if (has_index_) funnel_lines.push_back(&p_);
  Fill(funnel_.get(), funnel_lines, -y, y, t_now);
  std::snprintf(funnel_->title, sizeof(funnel_->title), "error e = x1 - yd [m]%s",
                has_funnel_ ? "   (P clipped at the axis; P(0) is infinite)" : "");

  if (has_delta_) Fill(decay_.get(), {&delta_}, 0, NiceCeil(1.15 * std::max(max_delta_, 1e-9)), t_now);

  // Inputs: ±1.5 ū when the input saturates, else the range of |v|.
  const double limit = std::isfinite(input_limit_) ? 1.5 * input_limit_ : NiceCeil(1.2 * std::max(max_abs_v_, 1e-9));
  Fill(input_.get(), {&v_, &u_}, -limit, limit, t_now);
  if (max_abs_v_ > limit) {
    std::snprintf(input_->title, sizeof(input_->title), "commanded v, applied u [N]   (|v| up to %.3g N, clipped)",
                  max_abs_v_);
  } else {
    std::snprintf(input_->title, sizeof(input_->title), "%s", "commanded v, applied u [N]");
  }
}

std::vector<mjvFigure*> EnvelopeFigures::figures() {
  std::vector<mjvFigure*> out = {funnel_.get()};
  if (decay_) out.push_back(decay_.get());
  out.push_back(input_.get());
  return out;
}

}  // namespace ppcbed
