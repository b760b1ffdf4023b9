// Errors in what the user gave: a file, a flag, a folder. The command line exits 2 for them.
// ConfigError (config_error.h) is the scenario kind, with file, line and key.
#pragma once

#include <stdexcept>

namespace ppcbed {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ppcbed
