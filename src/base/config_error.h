// Errors in user input. ParameterError is what Validate() methods and constructors throw:
// it carries the offending key (relative to its section) so the scenario loader can name
// the file and line where that key was written.
#pragma once

#include <stdexcept>
#include <string>

#include "base/input_error.h"
#include "base/number_format.h"  // FormatDouble: how every message quotes a number

namespace ppcbed {

// A complete, user-facing message: "<file>:<line>: <key>: <problem>".
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string key, const std::string& problem)
      : std::invalid_argument(key + ": " + problem), key_(std::move(key)), problem_(problem) {}
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string key_;
  std::string problem_;
};

}  // namespace ppcbed
