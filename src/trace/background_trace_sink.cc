#include "trace/background_trace_sink.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ppcbed {

BackgroundTraceSink::~BackgroundTraceSink() {
  if (!worker_.joinable()) return;
  Close(Stop::kNow);
  worker_.join();
}

void BackgroundTraceSink::Begin(const OutputLayout& columns) {
  downstream_->Begin(columns);
  columns_ = static_cast<size_t>(columns.size());
  ring_.assign(kRingRows * columns_, 0.0);
  worker_ = std::thread([this] { Work(); });
}

void BackgroundTraceSink::RethrowFailure() {
  if (failed_.load(std::memory_order_acquire)) std::rethrow_exception(failure_);
}

void BackgroundTraceSink::Row(const std::vector<double>& values) {
  if (values.size() != columns_ || !worker_.joinable()) {
    throw std::logic_error("trace row of " + std::to_string(values.size()) + " values for " +
                           std::to_string(columns_) + " columns (or a row before Begin)");
  }
  RethrowFailure();
  const size_t head = head_.load(std::memory_order_relaxed);
  while (head - tail_seen_ == kRingRows) {  // full: wait for the worker
    tail_seen_ = tail_.load(std::memory_order_acquire);
    if (head - tail_seen_ < kRingRows) break;
    RethrowFailure();
    std::this_thread::sleep_for(kFullWait);
  }
  std::copy(values.begin(), values.end(), ring_.begin() + static_cast<std::ptrdiff_t>((head % kRingRows) * columns_));
  head_.store(head + 1, std::memory_order_release);
}

size_t BackgroundTraceSink::HandOn(size_t from, size_t to, std::vector<double>* row) {
  for (size_t k = from; k < to; ++k) {
    const auto first = ring_.begin() + static_cast<std::ptrdiff_t>((k % kRingRows) * columns_);
    std::copy(first, first + static_cast<std::ptrdiff_t>(columns_), row->begin());
    downstream_->Row(*row);
  }
  return to;
}

void BackgroundTraceSink::Work() {
  std::vector<double> row(columns_);
  size_t tail = 0;
  for (;;) {
    Stop stop;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop = stop_;
    }
    if (stop == Stop::kNow) return;
    // Read after stop_: when the simulation said "after the last row", head_ holds that row.
    const size_t head = head_.load(std::memory_order_acquire);
    if (head == tail) {
      if (stop == Stop::kAfterLastRow) return;
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, kPoll, [&] { return stop_ != Stop::kNo; });
      continue;
    }
    try {
      tail = HandOn(tail, head, &row);
    } catch (...) {
      failure_ = std::current_exception();
      failed_.store(true, std::memory_order_release);
      return;
    }
    tail_.store(tail, std::memory_order_release);
  }
}

void BackgroundTraceSink::Close(Stop how) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = how;
  }
  wake_.notify_all();
}

void BackgroundTraceSink::Finish() {
  if (!worker_.joinable()) return;  // never begun
  Close(Stop::kAfterLastRow);
  worker_.join();
  RethrowFailure();
}

}  // namespace ppcbed
