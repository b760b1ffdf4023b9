// What a figure's axes need of its series: the largest |value|, the smallest non-zero |value|
// and the finite range, each over finite values only (a run's trace may hold ∞ and NaN, e.g.
// P(0) = ∞).
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace ppcbed {

inline double MaxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) {
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  }
  return m;
}

// ∞ when no value is finite and non-zero.
inline double MinPositiveAbs(const std::vector<double>& v) {
  double m = INFINITY;
  for (double x : v) {
    if (std::isfinite(x) && x != 0) m = std::min(m, std::abs(x));
  }
  return m;
}

// The smallest and largest finite value, over several series.
struct ValueRange {
  double lo = INFINITY, hi = -INFINITY;
  void Add(const std::vector<double>& v) {
    for (double x : v) {
      if (std::isfinite(x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  }
  // With zero inside and 8 % room at both ends.
  std::pair<double, double> Padded() const {
    const double a = std::min(lo, 0.0), b = std::max(hi, 0.0), pad = 0.08 * std::max(b - a, 1e-9);
    return {a - pad, b + pad};
  }
};

}  // namespace ppcbed
