// An offscreen provider without any window system: an EGL 3.3 core context on a GPU's device
// platform or on Mesa's surfaceless platform (llvmpipe), for machines whose Mesa no longer has
// OSMesa (removed in Mesa 25.1). It has no surface: draw into an OffscreenTarget.
// make_headless_context (headless_context.hpp) chooses between it and OsmesaContext.
#pragma once

#include <string>

#include "render/gl_context.hpp"

namespace riemlab::render {

namespace egl {
struct Handle;
}

class EglContext final : public GlContext {
 public:
  // Creates the context and makes it current. Throws std::runtime_error naming what EGL could not
  // do, or if riemlab was built without EGL.
  EglContext();
  ~EglContext() override;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current() override;
  const GlFunctions& gl() const override { return gl_; }
  // "EGL surfaceless" or "EGL device /dev/dri/renderD128".
  std::string provider() const override { return "EGL " + platform_; }

 private:
  egl::Handle* handle_ = nullptr;
  std::string platform_;
  GlFunctions gl_;
};

}  // namespace riemlab::render
