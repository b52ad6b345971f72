#include "render/offscreen_target.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace riemlab::render {
namespace {

void check_complete(const GlFunctions& gl, const char* what) {
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string("OffscreenTarget: ") + what +
                             " framebuffer incomplete (status 0x" +
                             std::to_string(static_cast<unsigned>(status)) + ")");
  }
}

GLuint renderbuffer(const GlFunctions& gl, int samples, GLenum format, int w, int h) {
  GLuint rb = 0;
  gl.GenRenderbuffers(1, &rb);
  gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  return rb;
}

}  // namespace

OffscreenTarget::OffscreenTarget(const GlFunctions& gl, const TargetSpec& spec)
    : gl_(gl), spec_(spec) {
  if (spec.width <= 0 || spec.height <= 0) {
    throw std::invalid_argument("OffscreenTarget: size must be positive");
  }
  if (spec_.format == TargetFormat::r32f) spec_.samples = 1;
  if (spec_.samples < 1) spec_.samples = 1;
  const int samples = spec_.samples > 1 ? spec_.samples : 0;
  const GLenum colour_format = spec_.format == TargetFormat::r32f ? GL_R32F : GL_RGBA8;

  gl.GenFramebuffers(1, &draw_fbo_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  colour_rb_ = renderbuffer(gl, samples, colour_format, spec.width, spec.height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb_);
  depth_rb_ = renderbuffer(gl, samples, GL_DEPTH_COMPONENT24, spec.width, spec.height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  check_complete(gl, "draw");

  if (samples > 0) {
    gl.GenFramebuffers(1, &resolve_fbo_);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    resolve_rb_ = renderbuffer(gl, 0, GL_RGBA8, spec.width, spec.height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_rb_);
    check_complete(gl, "resolve");
  }
  bind();
}

OffscreenTarget::~OffscreenTarget() {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLuint fbos[] = {draw_fbo_, resolve_fbo_};
  gl_.DeleteFramebuffers(2, fbos);
  const GLuint rbs[] = {colour_rb_, depth_rb_, resolve_rb_};
  gl_.DeleteRenderbuffers(3, rbs);
}

void OffscreenTarget::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  gl_.Viewport(0, 0, spec_.width, spec_.height);
}

void OffscreenTarget::resolve() const {
  if (spec_.format != TargetFormat::rgba8) {
    throw std::logic_error("OffscreenTarget::resolve on a float target");
  }
  if (resolve_fbo_ == 0) return;
  const int w = spec_.width, h = spec_.height;
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  gl_.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void OffscreenTarget::blit_to(GLuint fbo, int x, int y) const {
  if (spec_.format != TargetFormat::rgba8) {
    throw std::logic_error("OffscreenTarget::blit_to on a float target");
  }
  const int w = spec_.width, h = spec_.height;
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_ != 0 ? resolve_fbo_ : draw_fbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
  gl_.BlitFramebuffer(0, 0, w, h, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo);
}

Image OffscreenTarget::read_rgba() const {
  if (spec_.format != TargetFormat::rgba8) {
    throw std::logic_error("OffscreenTarget::read_rgba on a float target");
  }
  const int w = spec_.width, h = spec_.height;
  resolve();
  const GLuint read_fbo = resolve_fbo_ != 0 ? resolve_fbo_ : draw_fbo_;
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  Image bottom_up{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  gl_.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.rgba.data());
  Image image{w, h, std::vector<std::uint8_t>(bottom_up.rgba.size())};
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y) {
    std::copy_n(bottom_up.rgba.data() + static_cast<std::size_t>(h - 1 - y) * row, row,
                image.rgba.data() + static_cast<std::size_t>(y) * row);
  }
  bind();
  return image;
}

FloatImage OffscreenTarget::read_float() const {
  if (spec_.format != TargetFormat::r32f) {
    throw std::logic_error("OffscreenTarget::read_float on a colour target");
  }
  const int w = spec_.width, h = spec_.height;
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 4);
  std::vector<float> bottom_up(static_cast<std::size_t>(w) * h);
  gl_.ReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, bottom_up.data());
  FloatImage image{w, h, std::vector<float>(bottom_up.size())};
  for (int y = 0; y < h; ++y) {
    std::copy_n(bottom_up.data() + static_cast<std::size_t>(h - 1 - y) * w, w,
                image.values.data() + static_cast<std::size_t>(y) * w);
  }
  bind();
  return image;
}

}  // namespace riemlab::render
