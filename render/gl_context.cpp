#include "render/gl_context.hpp"

namespace riemlab::render {

std::string GlContext::description() const {
  const auto text = [this](GLenum what) {
    const auto* s = reinterpret_cast<const char*>(gl().GetString(what));
    return std::string(s != nullptr ? s : "?");
  };
  return text(GL_RENDERER) + " / " + text(GL_VERSION);
}

}  // namespace riemlab::render
