// A framebuffer to draw into and read back from, usable in any context (offscreen or window):
// a 4x multisampled colour + depth framebuffer resolved by a blit into a single-sample one, or a
// single-sample float (R32F) target for reading back raw field values.
#pragma once

#include "render/gl_functions.hpp"
#include "render/image.hpp"

namespace riemlab::render {

enum class TargetFormat {
  rgba8,  // colour; multisampled (samples > 1) and resolved on read
  r32f,   // one float per pixel, single-sample; for exact values (heatmap tests)
};

struct TargetSpec {
  int width = 1024;
  int height = 1024;
  int samples = 4;  // rgba8 only; llvmpipe's maximum is 4
  TargetFormat format = TargetFormat::rgba8;
};

class OffscreenTarget {
 public:
  // Needs a current context. Throws std::runtime_error if the framebuffer is incomplete.
  OffscreenTarget(const GlFunctions& gl, const TargetSpec& spec);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  int width() const { return spec_.width; }
  int height() const { return spec_.height; }
  const TargetSpec& spec() const { return spec_; }

  // Binds the framebuffer for drawing and sets the viewport to cover it.
  void bind() const;
  // Resolves (if multisampled) and reads the colour back, rows top-down. rgba8 only.
  Image read_rgba() const;
  // Resolves the multisampled colour into the single-sample copy blit_to() reads (no-op for a
  // single-sample target). rgba8 only.
  void resolve() const;
  // Copies the (resolved) colour unscaled into framebuffer `fbo` (0: a window's) with its lower
  // left corner at (x, y), then binds `fbo` for drawing. rgba8 only; call resolve() first.
  void blit_to(GLuint fbo, int x, int y) const;
  // Reads the float values back, rows top-down. r32f only.
  FloatImage read_float() const;

 private:
  const GlFunctions& gl_;
  TargetSpec spec_;
  GLuint draw_fbo_ = 0;
  GLuint colour_rb_ = 0;
  GLuint depth_rb_ = 0;
  GLuint resolve_fbo_ = 0;  // rgba8 with samples > 1
  GLuint resolve_rb_ = 0;
};

}  // namespace riemlab::render
