#include "cli/console_observer.h"

#include <iostream>

#include "cli/stop_signal.h"

namespace ppcbed {

ConsoleObserver::ConsoleObserver() : stop_(CatchStopSignals()) {}

void ConsoleObserver::Progress(const std::string& unit, long done, long total) {
  if (!bar_) bar_ = std::make_unique<ProgressBar>(unit);
  bar_->Update(done, total);
}

void ConsoleObserver::Notice(const std::string& message) { std::cerr << "ppcbed " << message << "\n"; }

}  // namespace ppcbed
