// Errors of the off-screen renderer and the video encoder (no GL, no encoder, write failed).
#pragma once

#include <stdexcept>
#include <string>

namespace ppcbed {

class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace ppcbed
