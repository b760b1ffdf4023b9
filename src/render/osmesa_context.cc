#include "render/osmesa_context.h"

#include <atomic>
#include <string>

#include "render/render_error.h"

#if PPCBED_WITH_VIDEO
#include <GL/osmesa.h>

#include "render/shared_library.h"
#endif

namespace ppcbed {

#if PPCBED_WITH_VIDEO

namespace {

std::atomic<long> contexts_created{0};

// OSMesa (with the LLVM it runs on: 0.07 s of loading) is opened by the first context, not at
// start-up. RTLD_GLOBAL: MuJoCo's GL loader looks OSMesaGetProcAddress up among the process's
// global symbols, at the first mjr_makeContext, which comes after this context is current.
struct OsMesaApi {
  decltype(&OSMesaCreateContextExt) create_context;
  decltype(&OSMesaMakeCurrent) make_current;
  decltype(&OSMesaDestroyContext) destroy_context;
};

const OsMesaApi& Api() {
  static const OsMesaApi api = [] {
    void* library = OpenSharedLibrary("OSMesa", PPCBED_OSMESA_LIBRARY, RTLD_NOW | RTLD_GLOBAL);
    const auto symbol = [library](auto* type, const char* name) {
      return SharedLibrarySymbol<decltype(type)>(library, PPCBED_OSMESA_LIBRARY, name);
    };
    return OsMesaApi{symbol(&OSMesaCreateContextExt, "OSMesaCreateContextExt"),
                     symbol(&OSMesaMakeCurrent, "OSMesaMakeCurrent"),
                     symbol(&OSMesaDestroyContext, "OSMesaDestroyContext")};
  }();
  return api;
}

}  // namespace

struct OsMesaContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;
};

OsMesaContext::OsMesaContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  const OsMesaApi& api = Api();
  impl_->context = api.create_context(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (impl_->context == nullptr) throw RenderError("OSMesa: cannot create an off-screen OpenGL context");
  contexts_created.fetch_add(1);
  impl_->buffer.resize(static_cast<size_t>(width) * height * 4);
  if (!api.make_current(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    api.destroy_context(impl_->context);
    throw RenderError("OSMesa: cannot make the " + std::to_string(width) + "x" + std::to_string(height) +
                      " context current");
  }
}

OsMesaContext::~OsMesaContext() {
  Api().make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  Api().destroy_context(impl_->context);
}

long OffscreenContextsCreated() { return contexts_created.load(); }

#else  // built with PPCBED_WITH_VIDEO=OFF: no OSMesa

struct OsMesaContext::Impl {};

OsMesaContext::OsMesaContext(int, int) {
  throw RenderError("this ppcbed was built with PPCBED_WITH_VIDEO=OFF: it has no off-screen OpenGL, so it draws no "
                    "scene and makes no video (rebuild with -DPPCBED_WITH_VIDEO=ON)");
}

OsMesaContext::~OsMesaContext() = default;

long OffscreenContextsCreated() { return 0; }

#endif

}  // namespace ppcbed
