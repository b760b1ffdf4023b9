// libFuzzer target for the scenario parser and the --set parser. Input: scenario YAML text,
// optionally followed by a line "%%" and one --set assignment per line. Any input must end in
// success or in a ConfigError (a user-facing message); any other exception, crash or
// sanitizer report is a bug. Crashes found become files in fuzz/regressions/, replayed by
// tests/src/scenario_fuzz_regressions_test.cc.
#include <cstdint>
#include <string>

#include "base/config_error.h"
#include "scenario_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    ppcbed::ParseScenarioInput(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const ppcbed::ConfigError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
