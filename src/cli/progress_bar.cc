#include "cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace ppcbed {

ProgressBar::ProgressBar(std::string unit, bool enabled)
    : unit_(std::move(unit)), enabled_(enabled && isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputc('\n', stderr);
}

void ProgressBar::Update(long done, long total) {
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < 1.0 && !drawn_) return;
  drawn_ = true;
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double left = rate > 0 ? (total - done) / rate : 0;
  const int width = 30;
  const int filled = total > 0 ? static_cast<int>(width * done / total) : width;
  std::fprintf(stderr, "\r[%s%s] %ld/%ld %s, %.0f %s/s, %.0f s left   ", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), done, total, unit_.c_str(), rate, unit_.c_str(), left);
  std::fflush(stderr);
}

}  // namespace ppcbed
