// Figures of merit of one closed-loop run, accumulated row by row (summary.json).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "output_layout.h"

namespace ppcbed {

// kUnbounded: the funnel P reopened wider than at the first update after t = 0 (docs/errors.md).
enum class RunStatus { kOk, kViolated, kDiverged, kUnbounded, kInterrupted };
const char* ToString(RunStatus status);

struct RunMetrics {
  RunStatus status = RunStatus::kOk;
  std::string reason;              // why a run ended early; empty for ok
  double end_time = 0.0;           // s: time reached (t of the last state)
  long control_updates = 0;        // rows of the trace
  std::optional<double> failure_time;   // s
  std::string failure_signal;      // e.g. "x1", "v", "|e|/P"
  double failure_value = 0.0;

  bool has_funnel = false;
  double max_e_over_P = 0.0;       // max over rows of |e|/P (P(0) = ∞ gives 0)
  double funnel_reopening = 1.0;   // max over rows of P(t) / min_{s≤t} P(s): 1 = never reopened
  double peak_abs_u = 0.0;         // N, applied
  double peak_abs_v = 0.0;         // N, commanded
  double iae = 0.0;                // ∫|e| dt, m·s (rectangle rule at the control period)
  double final_abs_e = 0.0;        // m, at end_time
  std::optional<double> settling_time;  // s: from here on |e| ≤ band; empty if never
  double settling_band = 0.0;      // m
  double saturated_fraction = 0.0; // share of updates with |v| > ū
  std::vector<std::string> warnings;    // engine warnings
  struct FinalSignal {
    std::string name;
    OutputRole role;
    double value;
  };
  std::vector<FinalSignal> final_signals;  // controller signals, last row
};

// The final value of the controller signal with `role` (e.g. kDecayRate), NaN if none.
double FinalValue(const RunMetrics& metrics, OutputRole role);

}  // namespace ppcbed
