// The checks scenario fields use (scenario_fields.h): each maps a value to the problem a user
// reads after "<file>:<line>: <key>: ", or to "" when the value is fine.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "number_format.h"

namespace ppcbed::check {

inline std::string Positive(double x) {
  return x > 0 && std::isfinite(x) ? "" : "must be a positive number (got " + FormatDouble(x) + ")";
}

inline std::string Finite(double x) { return std::isfinite(x) ? "" : "must be finite (got " + FormatDouble(x) + ")"; }

// Tolerances: any positive number.
inline std::string AboveZero(double x) { return x > 0 ? "" : "must be > 0 (got " + FormatDouble(x) + ")"; }

// An input limit ū: positive, or .inf for no saturation.
inline std::string PositiveOrInfinite(double x) {
  return x > 0 ? "" : "must be > 0 or .inf (got " + FormatDouble(x) + ")";
}

inline std::string AtLeastOne(int n) { return n >= 1 ? "" : "must be a whole number >= 1 (got " + std::to_string(n) + ")"; }

// H.264 with 4:2:0 chroma needs even frame sizes.
template <int kLargest>
std::string EvenPixels(int x) {
  if (x >= 64 && x <= kLargest && x % 2 == 0) return "";
  return "must be an even number of pixels from 64 to " + std::to_string(kLargest) + " (got " + std::to_string(x) +
         "); H.264 with 4:2:0 chroma needs even sizes";
}

// At least one frame per simulated second: below it the encoder's time base breaks down.
inline std::string FrameRate(double fps) {
  return fps >= 1 && fps <= 240 ? "" : "must be in [1, 240] frames per second (got " + FormatDouble(fps) + ")";
}

// Φ_i of an ODE plant: one row per parameter, one column per state.
inline std::string RegressorShape(const std::vector<std::vector<double>>& phi, size_t parameters, int order) {
  if (phi.size() == parameters && !phi.empty() && phi.front().size() == static_cast<size_t>(order)) return "";
  return "must have one row per parameter (" + std::to_string(parameters) + ") and one column per state (" +
         std::to_string(order) + ")";
}

// Strict-feedback form: φ1 depends on x1 only.
inline std::string StrictFeedback(const std::vector<std::vector<double>>& phi1, int order) {
  for (const auto& row : phi1) {
    if (order == 2 && row.size() == 2 && row[1] != 0.0) {
      return "may depend on x1 only (strict-feedback form): its x2 column must be 0";
    }
  }
  return "";
}

inline std::string StateExists(double x2, int order) {
  return order == 1 && x2 != 0.0 ? "the ode plant has order 1 (no phi2), so x2 does not exist" : "";
}

inline std::string PeriodFits(const std::optional<double>& period, double duration) {
  if (!period || *period <= duration) return "";
  return "is longer than the duration (" + FormatDouble(*period) + " s > " + FormatDouble(duration) + " s)";
}

}  // namespace ppcbed::check
