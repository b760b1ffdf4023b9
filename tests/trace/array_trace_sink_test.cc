#include "trace/array_trace_sink.h"

#include <gtest/gtest.h>

namespace ppcbed {
namespace {

OutputLayout TwoColumns() {
  OutputLayout columns;
  columns.Add(OutputRole::kTime, "s");
  columns.Add("s", "-");
  return columns;
}

TEST(ArrayTraceSinkTest, KeepsRowsInOneRowMajorBufferAndStartsAgainAtBegin) {
  ArrayTraceSink sink(3);
  sink.Begin(TwoColumns());
  sink.Row({0.0, 1.0});
  sink.Row({0.1, 2.0});
  EXPECT_EQ(sink.rows(), 2);
  EXPECT_EQ(sink.values(), (std::vector<double>{0.0, 1.0, 0.1, 2.0}));
  EXPECT_EQ(sink.columns().names(), (std::vector<std::string>{"t", "s"}));
  EXPECT_THROW(sink.Row({1.0}), std::logic_error);
  sink.Begin(TwoColumns());  // a reset episode
  EXPECT_EQ(sink.rows(), 0);
  sink.Row({0.0, 5.0});
  const std::vector<double> taken = sink.TakeValues();
  EXPECT_EQ(taken, (std::vector<double>{0.0, 5.0}));
}

TEST(ArrayTraceSinkTest, ATeeSendsEveryRowToBoth) {
  ArrayTraceSink a, b;
  TeeTraceSink tee(&a, &b);
  tee.Begin(TwoColumns());
  tee.Row({0.0, 1.0});
  EXPECT_EQ(a.values(), b.values());
  EXPECT_EQ(b.rows(), 1);
}

}  // namespace
}  // namespace ppcbed
