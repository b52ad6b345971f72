// An offscreen provider: an OSMesa 3.3 core context (llvmpipe). Needs no display. Draw into an
// OffscreenTarget; the context's own small buffer is never read. The other one is EglContext;
// make_headless_context (headless_context.hpp) chooses between them.
#pragma once

#include <memory>

#include "render/gl_context.hpp"

namespace riemlab::render {

class OsmesaContext final : public GlContext {
 public:
  // Creates the context and makes it current. Throws std::runtime_error if OSMesa cannot, or if
  // riemlab was built without it.
  OsmesaContext();
  ~OsmesaContext() override;
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  void make_current() override;
  const GlFunctions& gl() const override { return gl_; }
  std::string provider() const override { return "OSMesa"; }

 private:
  struct Impl;  // holds the OSMesaContext; GL/osmesa.h stays inside osmesa_context.cpp
  std::unique_ptr<Impl> impl_;
  GlFunctions gl_;
};

}  // namespace riemlab::render
