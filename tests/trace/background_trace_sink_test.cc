#include "trace/background_trace_sink.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace ppcbed {
namespace {

OutputLayout Columns(int count) {
  OutputLayout layout;
  for (int i = 0; i < count; ++i) layout.Add(std::string("c").append(std::to_string(i)), "[u]");
  return layout;
}

// Keeps every row; optionally slow, or failing at one row.
class Capture final : public TraceSink {
 public:
  void Begin(const OutputLayout& columns) override { columns_ = columns.size(); }
  void Row(const std::vector<double>& values) override {
    if (static_cast<long>(rows.size()) == fail_at) throw std::runtime_error("disk full");
    if (delay.count() > 0) std::this_thread::sleep_for(delay);
    rows.push_back(values);
  }
  int columns_ = 0;
  std::vector<std::vector<double>> rows;
  long fail_at = -1;
  std::chrono::microseconds delay{0};
};

std::vector<double> RowOf(long k, int columns) {
  std::vector<double> row(static_cast<size_t>(columns));
  for (int c = 0; c < columns; ++c) row[static_cast<size_t>(c)] = static_cast<double>(k) + 0.001 * c;
  return row;
}

// Many times the ring's rows, so that it wraps and the simulation has to wait for the
// worker: every row arrives, once, in order, with its values.
TEST(BackgroundTraceSinkTest, HandsOnEveryRowInOrder) {
  Capture capture;
  const long rows = 12 * static_cast<long>(BackgroundTraceSink::kRingRows);
  {
    BackgroundTraceSink sink(&capture);
    sink.Begin(Columns(7));
    for (long k = 0; k < rows; ++k) sink.Row(RowOf(k, 7));
    sink.Finish();
  }
  EXPECT_EQ(capture.columns_, 7);
  ASSERT_EQ(static_cast<long>(capture.rows.size()), rows);
  for (long k = 0; k < rows; ++k) ASSERT_EQ(capture.rows[static_cast<size_t>(k)], RowOf(k, 7)) << "row " << k;
}

// A downstream slower than the simulation: the ring fills, the simulation waits, nothing is
// lost.
TEST(BackgroundTraceSinkTest, WaitsForASlowDownstream) {
  Capture capture;
  capture.delay = std::chrono::microseconds(2);
  BackgroundTraceSink sink(&capture);
  sink.Begin(Columns(3));
  const long rows = 3 * static_cast<long>(BackgroundTraceSink::kRingRows);
  for (long k = 0; k < rows; ++k) sink.Row(RowOf(k, 3));
  sink.Finish();
  ASSERT_EQ(static_cast<long>(capture.rows.size()), rows);
  EXPECT_EQ(capture.rows.back(), RowOf(rows - 1, 3));
}

// The downstream's exception (a full disk) reaches the simulation thread: at a later Row, or
// at Finish when the run has ended meanwhile.
TEST(BackgroundTraceSinkTest, RethrowsTheDownstreamsFailure) {
  Capture capture;
  capture.fail_at = 100;
  BackgroundTraceSink sink(&capture);
  sink.Begin(Columns(2));
  bool thrown = false;
  for (long k = 0; k < 2000000 && !thrown; ++k) {
    try {
      sink.Row(RowOf(k, 2));
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "disk full");
      thrown = true;
    }
    if (k % 1000 == 999) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(thrown);
  EXPECT_THROW(sink.Finish(), std::runtime_error);
  EXPECT_EQ(capture.rows.size(), 100u);

  Capture at_end;
  at_end.fail_at = 5;
  BackgroundTraceSink short_run(&at_end);
  short_run.Begin(Columns(2));
  for (long k = 0; k < 10; ++k) short_run.Row(RowOf(k, 2));
  EXPECT_THROW(short_run.Finish(), std::runtime_error);
}

// A run that ends by an exception never reaches Finish: the destructor stops the worker
// without waiting for the downstream to take the rest.
TEST(BackgroundTraceSinkTest, DestructorWithoutFinishStops) {
  Capture capture;
  capture.delay = std::chrono::microseconds(1000);
  {
    BackgroundTraceSink sink(&capture);
    sink.Begin(Columns(2));
    for (long k = 0; k < 1000; ++k) sink.Row(RowOf(k, 2));
  }
  EXPECT_LT(capture.rows.size(), 1000u);
}

TEST(BackgroundTraceSinkTest, RowOfTheWrongSizeOrBeforeBeginIsAnError) {
  Capture capture;
  BackgroundTraceSink sink(&capture);
  EXPECT_THROW(sink.Row(RowOf(0, 2)), std::logic_error);
  sink.Begin(Columns(2));
  EXPECT_THROW(sink.Row(RowOf(0, 3)), std::logic_error);
  sink.Row(RowOf(0, 2));
  sink.Finish();
  EXPECT_EQ(capture.rows.size(), 1u);
}

}  // namespace
}  // namespace ppcbed
