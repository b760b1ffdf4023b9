// The per-level envelope parameters of the model-free funnel laws (lcppc, funnel): one value
// per level of a list-valued key, each positive and finite, and ρ∞ below ρ0 level by level.
// Throws ParameterError naming the key and the entry.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "base/config_error.h"

namespace ppcbed {

inline void RequirePositivePerLevel(const std::vector<double>& values, const char* key, int levels) {
  if (static_cast<int>(values.size()) != levels) {
    throw ParameterError(key, "needs one value per level, " + std::to_string(levels) + " for this plant (got " +
                                  std::to_string(values.size()) + ")");
  }
  for (size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] > 0) || !std::isfinite(values[i])) {
      throw ParameterError(key, "entry " + std::to_string(i + 1) + " must be positive (got " + FormatDouble(values[i]) + ")");
    }
  }
}

// `final_key`'s entries below `start_key`'s (same length, checked before).
inline void RequireBelowPerLevel(const std::vector<double>& final_values, const char* final_key,
                                 const std::vector<double>& start_values, const char* start_key) {
  for (size_t i = 0; i < final_values.size(); ++i) {
    if (final_values[i] < start_values[i]) continue;
    throw ParameterError(final_key, "entry " + std::to_string(i + 1) + " must be below " + start_key + "'s (got " +
                                        FormatDouble(final_values[i]) + " >= " + FormatDouble(start_values[i]) + ")");
  }
}

}  // namespace ppcbed
