// What a study (a sweep, a league, the paper, a comparison) tells its caller while it runs, and
// how the caller stops it. The command line implements it with a progress bar and its signal
// handler (cli/console_observer.h); a binding or a test with whatever it needs. Every method has
// a default that does nothing, so a caller overrides only what it uses.
#pragma once

#include <atomic>
#include <string>

#include "loop/run_metrics.h"

namespace ppcbed {

class StudyObserver {
 public:
  virtual ~StudyObserver() = default;

  // The flag that stops the study: polled between runs and inside them. When it is set, the
  // runs under way end as interrupted and the study returns with what is complete (nullptr:
  // never stopped).
  virtual const std::atomic<bool>* stop() const { return nullptr; }
  // `done` of `total` (`unit`: "runs") finished; from the study's own thread, about five times
  // a second and once at the end of a stretch.
  virtual void Progress(const std::string& /*unit*/, long /*done*/, long /*total*/) {}
  // The counted stretch has ended (a progress bar ends its line here).
  virtual void ProgressEnd() {}
  // One run finished, with its metrics: grid point `index` of the sweep in `out_dir` for the
  // controller labelled `controller`. Called from the worker threads, concurrently.
  virtual void RunFinished(const std::string& /*out_dir*/, long /*index*/, const std::string& /*controller*/,
                           const RunMetrics& /*metrics*/) {}
  // Something the user should know that is neither an error nor a result ("sweep --resume:
  // dropped a truncated last row of …").
  virtual void Notice(const std::string& /*message*/) {}
};

}  // namespace ppcbed
