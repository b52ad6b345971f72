#include "render/egl_context.hpp"

#include <stdexcept>

#include "render/egl_api.hpp"

namespace riemlab::render {

EglContext::EglContext() {
  handle_ = egl::create_core_context(platform_);
  try {
    gl_ = load_gl_functions(&egl::proc_address, "EGL");
  } catch (...) {
    egl::destroy(handle_);
    throw;
  }
}

EglContext::~EglContext() { egl::destroy(handle_); }

void EglContext::make_current() {
  if (!egl::make_current(handle_)) throw std::runtime_error("EGL: eglMakeCurrent failed");
}

}  // namespace riemlab::render
