// Moves a trace sink's work (trace.csv's number formatting and writing, about 60 ns per value,
// the largest cost of a traced run after mj_step) off the simulation thread. The downstream
// sees exactly the rows, in exactly the order, it would have seen directly.
//
// Rows go through a single-producer, single-consumer ring: the simulation copies a row in and
// publishes it with one release store; the worker polls the ring every kPoll and hands what
// it finds on. So the simulation makes no system call and takes no lock per row or per block
// (the block queue this replaced woke the worker once per 512 rows), and the worker stays
// at most a poll behind, so Finish waits for a fraction of a millisecond, not for a block.
// The simulation waits only when the ring is full (the downstream is slower than it).
//
// Ring and poll are sized by measurement (the flexible joint's loop as bench/stepping_bench
// runs it, 20 s runs, 50 paired trials, trace.csv's cost a row over the untraced loop): 1024
// rows polled every 500 µs cost 110–132 ns a row, 2048 rows every 1 ms 86–90 ns, 4096 rows
// every 2 ms 79–86 ns.
// A waking worker and the lines it has just read cost the simulation thread time on this
// 2-core machine; fewer wakes and a ring the worker has let go of cost less. The last poll's
// rows are formatted after the last row: at 2 ms, about half a millisecond at Finish.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "trace/trace_sink.h"

namespace ppcbed {

class BackgroundTraceSink final : public TraceSink {
 public:
  explicit BackgroundTraceSink(TraceSink* downstream) : downstream_(downstream) {}
  // Stops the worker; rows it has not handed on yet are dropped (Finish() was not reached).
  ~BackgroundTraceSink() override;

  // Forwarded at once, on the calling thread; then the worker starts.
  void Begin(const OutputLayout& columns) override;
  // Rethrows, on the simulation thread, the first exception the downstream threw (a full disk
  // ends the run as it would without the worker). Throws std::logic_error for a row whose
  // size is not the layout's, or a row before Begin.
  void Row(const std::vector<double>& values) override;
  // Hands on every row, waits for the worker and rethrows its exception, if any.
  void Finish();

  // 4096 rows hold 12 ms of simulation at 3 µs a row, six polls (720 kB at 22 columns).
  static constexpr size_t kRingRows = 4096;
  static constexpr std::chrono::microseconds kPoll{2000};

 private:
  static constexpr std::chrono::microseconds kFullWait{50};  // the simulation's pause when full

  enum class Stop { kNo, kAfterLastRow, kNow };

  void Work();
  size_t HandOn(size_t from, size_t to, std::vector<double>* row);  // returns the new tail
  void Close(Stop how);  // tells the worker to stop and wakes it
  void RethrowFailure();

  TraceSink* downstream_;
  size_t columns_ = 0;
  std::vector<double> ring_;  // kRingRows rows of columns_ values
  // head_: rows published by the simulation; tail_: rows handed on by the worker. Each side
  // keeps its own copy of the other's counter and reloads it only when it must.
  alignas(64) std::atomic<size_t> head_{0};
  size_t tail_seen_ = 0;  // the simulation's copy of tail_
  alignas(64) std::atomic<size_t> tail_{0};
  alignas(64) std::atomic<bool> failed_{false};
  std::exception_ptr failure_;  // written by the worker before failed_ is set
  std::mutex mutex_;            // for stop_ and the worker's sleep
  std::condition_variable wake_;
  Stop stop_ = Stop::kNo;
  std::thread worker_;
};

}  // namespace ppcbed
