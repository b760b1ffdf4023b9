// Receives the trace of a run, one row per control update (trace.csv, the video's feed,
// tests' captures).
#pragma once

#include <vector>

#include "trace/output_layout.h"

namespace ppcbed {

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // Once, before the first row: the columns, by name, unit and role.
  virtual void Begin(const OutputLayout& columns) = 0;
  // One row, a value per column.
  virtual void Row(const std::vector<double>& values) = 0;
};

}  // namespace ppcbed
