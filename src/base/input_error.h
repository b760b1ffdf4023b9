// Errors in what the user gave: a file, a flag, a folder. The command line exits 2 for them.
// ConfigError (config_error.h) is the scenario kind, with file, line and key.
#pragma once

#include <string>

#include "base/error.h"

namespace ppcbed {

class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(Kind::kInput, what) {}
};

}  // namespace ppcbed
