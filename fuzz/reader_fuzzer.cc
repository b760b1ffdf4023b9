// libFuzzer target for the readers of ppcbed's own output files (reader_input.h). Any input must
// end in success or in an InputError naming the file; any other exception, crash or sanitizer
// report is a bug.
#include <cstdint>
#include <string>

#include "base/input_error.h"
#include "reader_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    ppcbed::ReadFileInput(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const ppcbed::InputError&) {
    // The expected outcome for a damaged file.
  }
  return 0;
}
