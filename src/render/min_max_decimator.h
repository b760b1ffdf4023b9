// Decimation of a streamed signal for plotting: [t0, t1] is cut into fixed buckets (about
// one a pixel), and each keeps its smallest and largest sample in time order, so spikes and
// saturation edges survive and a frame draws the same number of points at any time.
// Samples arrive in time order; non-finite values are skipped.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace ppcbed {

class MinMaxDecimator {
 public:
  // At most 2·buckets points come out.
  MinMaxDecimator(double t0, double t1, int buckets) : t0_(t0), t1_(t1), buckets_(buckets) {}

  void Add(double t, double value) {
    if (!std::isfinite(value)) return;
    const int b = std::clamp(static_cast<int>((t - t0_) / (t1_ - t0_) * buckets_), 0, buckets_ - 1);
    if (entries_.empty() || entries_.back().bucket != b) {
      entries_.push_back({b, {t, value}, {t, value}});
      return;
    }
    Entry& e = entries_.back();
    if (value < e.low.second) e.low = {t, value};
    if (value > e.high.second) e.high = {t, value};
  }

  // The decimated points up to now, in time order.
  template <typename Emit>
  void ForEach(Emit&& emit) const {
    for (const Entry& e : entries_) {
      const bool low_first = e.low.first <= e.high.first;
      emit(low_first ? e.low : e.high);
      if (e.low.first != e.high.first) emit(low_first ? e.high : e.low);
    }
  }

 private:
  struct Entry {
    int bucket;
    std::pair<double, double> low, high;  // (t, value)
  };
  double t0_, t1_;
  int buckets_;
  std::vector<Entry> entries_;
};

}  // namespace ppcbed
