// Draws a Scene with a Camera into the framebuffer that is bound (an OffscreenTarget, or a
// window's default framebuffer). The same code serves the window and the offscreen writer: they
// differ only in their GL context and in what happens to the pixels afterwards.
//
//   OsmesaContext context;                      // or GlfwWindow window(...)
//   Renderer renderer(context.gl());
//   OffscreenTarget target(context.gl(), {1024, 1024});
//   renderer.draw(scene, scene.camera, {1024, 1024});
//   write_png("out.png", target.read_rgba());
#pragma once

#include <array>
#include <memory>

#include "render/camera.hpp"
#include "render/gl_functions.hpp"
#include "render/scene.hpp"
#include "render/shader.hpp"

namespace riemlab::render {

class Overlay;
class FlatBatch;

class Renderer {
 public:
  // Needs a current context; compiles the shaders of shaders/ (throws ShaderError on failure).
  explicit Renderer(const GlFunctions& gl);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears the bound framebuffer (viewport (0, 0, width, height)) to the scene's background and
  // draws every primitive, then the 2-D overlay (labels, colour bar, charts).
  void draw(const Scene& scene, const Camera& camera, const Viewport& viewport);

  // For a float (R32F) target: the raw value of scene.sphere.heatmap's field at the sphere point
  // under each pixel centre; NaN where the sphere is not hit. Draws nothing else.
  void draw_field_values(const Scene& scene, const Camera& camera, const Viewport& viewport);

 private:
  struct SphereUniforms;
  void draw_sphere(const SphereSurface& sphere, const Camera& camera, const Viewport& viewport,
                   bool raw_values);
  void draw_ellipsoid(const Ellipsoid& ellipsoid, const Camera& camera, const Viewport& viewport);
  // Leaves depth writes as `write_depth` says.
  void draw_flat(const FlatBatch& batch, bool write_depth);

  const GlFunctions& gl_;
  // sphere.frag compiled for a number of field terms (0: no heatmap), on first use.
  const ShaderProgram& sphere_program(int terms);
  std::array<std::unique_ptr<ShaderProgram>, kMaxFieldTerms + 1> sphere_programs_;
  ShaderProgram mesh_program_;
  ShaderProgram flat_program_;
  GLuint quad_vao_ = 0, quad_vbo_ = 0;
  GLuint flat_vao_ = 0, flat_vbo_ = 0;
  GLuint mesh_vao_ = 0, mesh_vbo_ = 0, mesh_ibo_ = 0;
  GLsizei mesh_index_count_ = 0;
  std::unique_ptr<Overlay> overlay_;  // made on first use: ImGui's setup costs time
};

}  // namespace riemlab::render
