// Built instead of egl_api.cpp when EGL was not found at configure time (render/CMakeLists.txt):
// the headless choice (headless_context.hpp) then never offers EGL.
#include <stdexcept>

#include "render/egl_api.hpp"

namespace riemlab::render::egl {

bool available() { return false; }

Handle* create_core_context(std::string&) {
  throw std::runtime_error("riemlab was built without EGL (libegl-dev was not found when it was configured)");
}

void destroy(Handle*) {}
bool make_current(Handle*) { return false; }
void* proc_address(const char*) { return nullptr; }

}  // namespace riemlab::render::egl
