// A one-line progress bar on stderr for long jobs (sweeps, video renders): drawn only when
// stderr is a terminal and the job has run for over a second, so logs and pipes stay clean.
#pragma once

#include <chrono>
#include <string>

namespace ppcbed {

class ProgressBar {
 public:
  // `unit`: what is counted ("runs", "frames"). `enabled`: false for --quiet callers.
  explicit ProgressBar(std::string unit, bool enabled = true);
  ~ProgressBar();  // ends the line if one was drawn

  void Update(long done, long total);

 private:
  std::string unit_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ppcbed
