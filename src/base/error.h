// The one base of ppcbed's errors: every error a library call throws for what it was given or
// met is an ppcbed::Error of one kind. The command line maps the kind to its exit code in one
// place (cli/exit_codes.cc); a binding maps it to its language's exception.
#pragma once

#include <stdexcept>
#include <string>

namespace ppcbed {

class Error : public std::runtime_error {
 public:
  enum class Kind {
    kInput,   // what the user gave: a scenario, a flag, a file, a folder (InputError, ConfigError)
    kModel,   // an MJCF model MuJoCo refused, or a MuJoCo error (MujocoError)
    kRender,  // no GL context, no encoder, a video that could not be written (RenderError)
    kIo,      // a file that could not be read or written for reasons other than its content (IoError)
  };
  Error(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// "input", "model", "render", "io".
inline const char* ToString(Error::Kind kind) {
  switch (kind) {
    case Error::Kind::kInput: return "input";
    case Error::Kind::kModel: return "model";
    case Error::Kind::kRender: return "render";
    case Error::Kind::kIo: return "io";
  }
  return "?";
}

}  // namespace ppcbed
