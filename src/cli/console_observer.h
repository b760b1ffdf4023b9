// The command line's StudyObserver: the stop flag of SIGINT/SIGTERM (stop_signal.h), a progress
// bar on stderr (a terminal only, for stretches over a second: progress_bar.h), and notices
// on stderr as "ppcbed <notice>".
#pragma once

#include <memory>
#include <string>

#include "cli/progress_bar.h"
#include "study/study_observer.h"

namespace ppcbed {

class ConsoleObserver final : public StudyObserver {
 public:
  // Installs the signal handlers.
  ConsoleObserver();

  const std::atomic<bool>* stop() const override { return stop_; }
  void Progress(const std::string& unit, long done, long total) override;
  void ProgressEnd() override { bar_.reset(); }
  void Notice(const std::string& message) override;

 private:
  const std::atomic<bool>* stop_;
  std::unique_ptr<ProgressBar> bar_;  // from the first Progress of a stretch to its end
};

}  // namespace ppcbed
