// The video's live plots, drawn by MuJoCo's own mjvFigure/mjr_figure in the same GL buffer
// as the scene: e(t) between ±P(t) and ±p(t), the decay rate δ(t), and the commanded v(t)
// and applied u(t) with the ±ū lines, on a fixed time axis [0, t_end] with a cursor at the
// frame's time. Each line is decimated (min/max per bucket) below the 1000-point limit.
//
// The value axes depend only on the samples up to the frame's time (so a video is the same
// however fast the simulation ran): ±(1.3·max|e| so far) rounded up to a 1-2-4-5 step, P
// clipped there (P(0) = ∞; the title says so), δ from 0 to 1.15·max δ, inputs ±1.5·ū.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "min_max_decimator.h"
#include "trace_feed.h"

namespace ppcbed {

class EnvelopeFigures {
 public:
  // `input_limit` ū in N (∞: no ±ū lines, the input axis follows |v|).
  EnvelopeFigures(double t_end, double input_limit, bool has_funnel, bool has_index, bool has_delta);

  // Every trace row, in order.
  void Add(const VideoSample& sample);
  // Fills the figures with the samples added so far and puts the cursor at `t_now`.
  void Update(double t_now);

  // The funnel figure, then δ (when the controller has one), then the inputs.
  std::vector<mjvFigure*> figures();

 private:
  struct Line {
    const char* name;
    const unsigned char* bgr;
    MinMaxDecimator data;
    bool mirrored;  // drawn as a ± pair (the funnel bounds)
  };
  // Writes `lines` (clipped to [lo, hi]), the ±ū lines of the input figure and the cursor at
  // `t_now` into `figure`; returns the lines used.
  int Fill(mjvFigure* figure, const std::vector<const Line*>& lines, double lo, double hi, double t_now) const;

  double t_end_, input_limit_;
  bool has_funnel_, has_index_, has_delta_;
  double max_abs_e_ = 0, max_delta_ = 0, max_abs_v_ = 0;
  Line e_, P_, p_, delta_, v_, u_;
  std::unique_ptr<mjvFigure> funnel_, decay_, input_;  // ~800 kB each: on the heap
};

// The smallest of 1, 2, 4, 5 × 10^k at or above x > 0 (axis limits whose halves are round).
double NiceCeil(double x);

}  // namespace ppcbed
