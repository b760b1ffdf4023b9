#include "trace/array_trace_sink.h"

#include <stdexcept>

namespace ppcbed {

void ArrayTraceSink::Begin(const OutputLayout& columns) {
  columns_ = columns;
  values_.clear();
  if (reserve_rows_ > 0) values_.reserve(static_cast<size_t>(reserve_rows_) * static_cast<size_t>(columns.size()));
}

void ArrayTraceSink::Row(const std::vector<double>& values) {
  if (static_cast<int>(values.size()) != columns_.size()) {
    throw std::logic_error("ArrayTraceSink: a row of " + std::to_string(values.size()) + " values for " +
                           std::to_string(columns_.size()) + " columns");
  }
  values_.insert(values_.end(), values.begin(), values.end());
}

}  // namespace ppcbed
