// The only file that includes GL/osmesa.h (which pulls GL/gl.h, incompatible with glcorearb.h).
#include <GL/osmesa.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/osmesa_context.hpp"

namespace riemlab::render {

struct OsmesaContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // the context's own tiny colour buffer (never read)
  static constexpr int kSize = 16;
};

namespace {
void* osmesa_proc(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}
}  // namespace

OsmesaContext::OsmesaContext() : impl_(std::make_unique<Impl>()) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error("OSMesa: could not create a 3.3 core profile context");
  }
  impl_->buffer.assign(Impl::kSize * Impl::kSize * 4, 0);
  make_current();
  gl_ = load_gl_functions(&osmesa_proc, "OSMesa");
}

OsmesaContext::~OsmesaContext() {
  if (impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, Impl::kSize,
                         Impl::kSize)) {
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
  }
}

}  // namespace riemlab::render
