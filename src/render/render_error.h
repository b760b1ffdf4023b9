// Errors of the off-screen renderer and the video encoder (no GL, no encoder, write failed).
#pragma once

#include <string>

#include "base/error.h"

namespace ppcbed {

class RenderError : public Error {
 public:
  explicit RenderError(const std::string& what) : Error(Kind::kRender, what) {}
};

}  // namespace ppcbed
