// A GL context provider: something that owns an OpenGL 3.3+ core context and the function table
// loaded from it. Two providers: OsmesaContext (offscreen, no display) and GlfwWindow (a window).
// Everything else (Renderer, OffscreenTarget, the ImGui overlay) only sees this interface.
#pragma once

#include <string>

#include "render/gl_functions.hpp"

namespace riemlab::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  virtual const GlFunctions& gl() const = 0;
  // "OSMesa" or "GLFW"
  virtual std::string provider() const = 0;
  // GL_RENDERER and GL_VERSION of the current context, e.g. "llvmpipe (LLVM 15, 256 bits) / 4.5 ..."
  std::string description() const;
};

}  // namespace riemlab::render
