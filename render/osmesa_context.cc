#include "osmesa_context.h"

#include <GL/osmesa.h>

#include <atomic>
#include <string>

#include "render_error.h"

namespace ppcbed {

namespace {
std::atomic<long> contexts_created{0};
}  // namespace

struct OsMesaContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;
};

OsMesaContext::OsMesaContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (impl_->context == nullptr) throw RenderError("OSMesa: cannot create an off-screen OpenGL context");
  contexts_created.fetch_add(1);
  impl_->buffer.resize(static_cast<size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->context);
    throw RenderError("OSMesa: cannot make the " + std::to_string(width) + "x" + std::to_string(height) +
                      " context current");
  }
}

OsMesaContext::~OsMesaContext() {
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(impl_->context);
}

long OffscreenContextsCreated() { return contexts_created.load(); }

}  // namespace ppcbed
