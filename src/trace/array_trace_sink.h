// A trace kept in memory, row-major in one growing buffer (rows × columns): what a binding
// hands out as one array whose columns are views, with no copy per column or per element.
#pragma once

#include <vector>

#include "trace/output_layout.h"
#include "trace/trace_sink.h"

namespace ppcbed {

class ArrayTraceSink : public TraceSink {
 public:
  // Room for `rows` rows is taken at Begin, so a run of known length never reallocates.
  explicit ArrayTraceSink(long reserve_rows = 0) : reserve_rows_(reserve_rows) {}

  // Starts again with these columns (a reset episode sends them again).
  void Begin(const OutputLayout& columns) override;
  void Row(const std::vector<double>& values) override;

  const OutputLayout& columns() const { return columns_; }
  long rows() const { return columns_.size() == 0 ? 0 : static_cast<long>(values_.size()) / columns_.size(); }
  const std::vector<double>& values() const { return values_; }
  // Hands the buffer over (the sink is empty after it).
  std::vector<double> TakeValues() { return std::move(values_); }

 private:
  long reserve_rows_;
  OutputLayout columns_;
  std::vector<double> values_;
};

// Sends every row to two sinks (a run's trace.csv and a copy in memory).
class TeeTraceSink : public TraceSink {
 public:
  TeeTraceSink(TraceSink* first, TraceSink* second) : first_(first), second_(second) {}
  void Begin(const OutputLayout& columns) override {
    first_->Begin(columns);
    second_->Begin(columns);
  }
  void Row(const std::vector<double>& values) override {
    first_->Row(values);
    second_->Row(values);
  }

 private:
  TraceSink* first_;
  TraceSink* second_;
};

}  // namespace ppcbed
