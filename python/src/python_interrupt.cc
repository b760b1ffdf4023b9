#include "python_interrupt.h"

#include <pthread.h>

#include <cstring>

namespace ppcbed::python {
namespace {

std::atomic<bool> interrupt_flag{false};
const pthread_t main_thread = pthread_self();  // the module is imported on Python's main thread

extern "C" void SetInterruptFlag(int) { interrupt_flag.store(true); }

}  // namespace

StopOnInterrupt::StopOnInterrupt() {
  interrupt_flag.store(false);
  if (!pthread_equal(pthread_self(), main_thread)) return;
  struct sigaction action {};
  action.sa_handler = SetInterruptFlag;
  sigemptyset(&action.sa_mask);
  installed_ = sigaction(SIGINT, &action, &previous_) == 0;
}

StopOnInterrupt::~StopOnInterrupt() {
  if (installed_) sigaction(SIGINT, &previous_, nullptr);
}

const std::atomic<bool>* StopOnInterrupt::flag() const { return &interrupt_flag; }

bool StopOnInterrupt::interrupted() const { return interrupt_flag.load(); }

}  // namespace ppcbed::python
