// Rows stream to sweep.csv in grid order, whatever order the worker threads finish them in;
// only the out-of-order window is held in memory. Each row is flushed as it is written, so an
// interrupted sweep keeps every row it finished (for --resume).
#pragma once

#include <map>
#include <mutex>
#include <string>

#include "base/output_file.h"

namespace ppcbed {

class OrderedRowWriter {
 public:
  explicit OrderedRowWriter(OutputFile* file) : file_(file) {}
  // Row at `position` of the run order. Throws IoError when the write fails.
  void Put(size_t position, std::string row);
  // After an interrupt: the finished rows still waiting for an earlier one, out of order.
  void FlushOutOfOrder();
  long written() const { return written_; }
  bool in_order() const { return in_order_; }

 private:
  void Write(const std::string& row);
  OutputFile* file_;
  std::mutex mutex_;
  std::map<size_t, std::string> pending_;
  size_t next_ = 0;
  long written_ = 0;
  bool in_order_ = true;
};

}  // namespace ppcbed
