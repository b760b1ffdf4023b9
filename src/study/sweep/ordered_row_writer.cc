#include "study/sweep/ordered_row_writer.h"

namespace ppcbed {

void OrderedRowWriter::Put(size_t position, std::string row) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.emplace(position, std::move(row));
  while (!pending_.empty() && pending_.begin()->first == next_) {
    Write(pending_.begin()->second);
    pending_.erase(pending_.begin());
    ++next_;
  }
}

void OrderedRowWriter::FlushOutOfOrder() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [position, row] : pending_) Write(row);
  if (!pending_.empty()) in_order_ = false;
  pending_.clear();
}

void OrderedRowWriter::Write(const std::string& row) {
  file_->Write(row + "\n");
  file_->Flush();
  ++written_;
}

}  // namespace ppcbed
