// A failure to read or write a file that is not the user's input being wrong: a full disk,
// an unwritable folder, a rename that failed. The command line exits 5 for it (docs/errors.md),
// never 2 ("bad input").
#pragma once

#include <string>

#include "base/error.h"

namespace ppcbed {

class IoError : public Error {
 public:
  explicit IoError(const std::string& what) : Error(Kind::kIo, what) {}
};

}  // namespace ppcbed
