#include "loop/run_metrics.h"

#include <cmath>

namespace ppcbed {

const char* ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kViolated: return "violated";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kUnbounded: return "unbounded";
    case RunStatus::kInterrupted: return "interrupted";
    case RunStatus::kControllerError: return "controller_error";
  }
  return "?";
}

double FinalValue(const RunMetrics& metrics, OutputRole role) {
  for (const auto& s : metrics.final_signals) {
    if (s.role == role) return s.value;
  }
  return NAN;
}

}  // namespace ppcbed
