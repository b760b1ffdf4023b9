// A TraceSink that keeps the trace in memory, for tests that check every control update.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "trace/trace_sink.h"

namespace ppcbed::testing {

class TraceCapture final : public TraceSink {
 public:
  void Begin(const OutputLayout& c) override { columns = c.names(); }
  void Row(const std::vector<double>& v) override { rows.push_back(v); }

  // Index of a column; a missing one fails the test.
  int Column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    EXPECT_NE(it, columns.end()) << "no trace column " << name;
    return static_cast<int>(it - columns.begin());
  }
  std::vector<double> Values(const std::string& name) const {
    const int c = Column(name);
    std::vector<double> values;
    for (const auto& row : rows) values.push_back(row[c]);
    return values;
  }

  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

}  // namespace ppcbed::testing
