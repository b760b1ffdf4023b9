// Truncated Taylor series in time about the update time: c[j] = f^(j)(t)/j! for j ≤ order.
// The funnel controller for relative degree r builds e_{k+1} = ė_k + k_k e_k, so it needs the
// time derivatives of e_k, k_k and ψ_k up to order r − 1 − k: arithmetic on these series
// carries them exactly (the chain rule in time), with no symbolic differentiation.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace ppcbed {

struct TimeSeries {
  static constexpr int kMaxOrder = 4;
  std::array<double, kMaxOrder + 1> c{};
  int order = 0;

  static TimeSeries Constant(double value, int order) {
    TimeSeries s;
    s.c[0] = value;
    s.order = order;
    return s;
  }
  double value() const { return c[0]; }

  // d/dt: one order less.
  TimeSeries Derivative() const {
    TimeSeries d;
    d.order = order - 1;
    for (int j = 0; j < order; ++j) d.c[static_cast<size_t>(j)] = (j + 1) * c[static_cast<size_t>(j + 1)];
    return d;
  }
};

inline TimeSeries operator+(const TimeSeries& a, const TimeSeries& b) {
  TimeSeries s;
  s.order = std::min(a.order, b.order);
  for (int j = 0; j <= s.order; ++j) s.c[static_cast<size_t>(j)] = a.c[static_cast<size_t>(j)] + b.c[static_cast<size_t>(j)];
  return s;
}

inline TimeSeries operator-(double a, const TimeSeries& b) {
  TimeSeries s = b;
  s.c[0] = a - b.c[0];
  for (int j = 1; j <= s.order; ++j) s.c[static_cast<size_t>(j)] = -b.c[static_cast<size_t>(j)];
  return s;
}

// Cauchy product.
inline TimeSeries operator*(const TimeSeries& a, const TimeSeries& b) {
  TimeSeries s;
  s.order = std::min(a.order, b.order);
  for (int j = 0; j <= s.order; ++j) {
    double sum = a.c[0] * b.c[static_cast<size_t>(j)];
    for (int i = 1; i <= j; ++i) sum += a.c[static_cast<size_t>(i)] * b.c[static_cast<size_t>(j - i)];
    s.c[static_cast<size_t>(j)] = sum;
  }
  return s;
}

// a/b from b·q = a, coefficient by coefficient (b's value must not be 0).
inline TimeSeries operator/(const TimeSeries& a, const TimeSeries& b) {
  TimeSeries q;
  q.order = std::min(a.order, b.order);
  for (int j = 0; j <= q.order; ++j) {
    double sum = a.c[static_cast<size_t>(j)];
    for (int i = 1; i <= j; ++i) sum -= b.c[static_cast<size_t>(i)] * q.c[static_cast<size_t>(j - i)];
    q.c[static_cast<size_t>(j)] = sum / b.c[0];
  }
  return q;
}

inline TimeSeries operator/(double a, const TimeSeries& b) { return TimeSeries::Constant(a, b.order) / b; }

}  // namespace ppcbed
