// Opening a shared library at run time, for what only some processes need (the video encoder
// module, OSMesa): loaded once by its caller, never unloaded, and every failure a RenderError
// that names the library and the loader's reason.
#pragma once

#include <dlfcn.h>

#include <string>

#include "render/render_error.h"

namespace ppcbed {

// `what` says what the library is for, e.g. "the video encoder module".
inline void* OpenSharedLibrary(const std::string& what, const char* path, int flags) {
  void* library = dlopen(path, flags);
  if (library == nullptr) throw RenderError("cannot load " + what + " " + path + ": " + dlerror());
  return library;
}

template <class Function>
Function SharedLibrarySymbol(void* library, const char* path, const char* name) {
  void* symbol = dlsym(library, name);
  if (symbol == nullptr) throw RenderError(std::string(path) + " has no " + name);
  return reinterpret_cast<Function>(symbol);
}

}  // namespace ppcbed
