#include "render/osmesa_context.hpp"

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "render/osmesa_api.hpp"

namespace riemlab::render {

struct OsmesaContext::Impl {
  osmesa::Handle* context = nullptr;
  std::vector<std::uint8_t> buffer;  // the context's own tiny colour buffer (never read)
  static constexpr int kSize = 16;
};

OsmesaContext::OsmesaContext() : impl_(std::make_unique<Impl>()) {
  if (!osmesa::available()) {
    throw std::runtime_error(
        "riemlab was built without OSMesa (libosmesa6-dev was not found when it was configured)");
  }
  impl_->context = osmesa::create_core_context();
  if (impl_->context == nullptr) {
    throw std::runtime_error("OSMesa: could not create a 3.3 core profile context");
  }
  impl_->buffer.assign(Impl::kSize * Impl::kSize * 4, 0);
  make_current();
  gl_ = load_gl_functions(&osmesa::proc_address, "OSMesa");
}

OsmesaContext::~OsmesaContext() { osmesa::destroy(impl_->context); }

void OsmesaContext::make_current() {
  if (!osmesa::make_current(impl_->context, impl_->buffer.data(), Impl::kSize, Impl::kSize)) {
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
  }
}

}  // namespace riemlab::render
