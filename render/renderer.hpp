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
#include <cstdint>
#include <memory>
#include <vector>

#include "render/camera.hpp"
#include "render/field_grid.hpp"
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

  // For a float (R32F) target: the value of scene.sphere.heatmap's field that draw() colours at
  // the sphere point under each pixel centre (the baked cube map's bilinear value); NaN where the
  // sphere is not hit. Draws nothing else.
  void draw_field_values(const Scene& scene, const Camera& camera, const Viewport& viewport);

  // The baked field of a heatmap as draw() uses it: baked (render/field_grid.hpp) on first use
  // and kept for the last few fields drawn, so a field is baked once per edit, not per frame.
  const FieldGrid& field_grid(const SphereField& field);
  // How many fields have been baked so far (for tests and benchmarks).
  std::uint64_t bakes() const { return bakes_; }

  // Interactive drawing (the explorer while a drag changes the scene every frame): a heatmap
  // whose field has no bake yet is baked at kDraftFieldFaceSize (field_grid.hpp, a seventh of the
  // work and upload) instead of kFieldFaceSize; a field already baked at full size keeps it. Off
  // by default and for every image written.
  void set_interactive(bool interactive) { interactive_ = interactive; }

 private:
  struct SphereUniforms;
  void draw_sphere(const SphereSurface& sphere, const Camera& camera, const Viewport& viewport,
                   bool raw_values);
  void draw_ellipsoid(const Ellipsoid& ellipsoid, const Camera& camera, const Viewport& viewport);
  // Leaves depth writes as `write_depth` says.
  void draw_flat(const FlatBatch& batch, bool write_depth);

  // A baked field and its cube map texture, most recently used last.
  struct FieldTexture {
    SphereField field;
    FieldGrid grid;
    GLuint texture = 0;
  };
  FieldTexture& field_texture(const SphereField& field);
  static constexpr std::size_t kCachedFields = 6;

  // sphere.frag's variants (its FIELD, COLORMAP, CONTOURS, OUTPUT_VALUE; ORTHOGRAPHIC or not),
  // compiled on first use.
  enum class SphereVariant { plain, values, paper, viridis, paper_contours, viridis_contours, count };
  const ShaderProgram& sphere_program(SphereVariant variant, bool orthographic);

  const GlFunctions& gl_;
  std::array<std::unique_ptr<ShaderProgram>, 2 * static_cast<std::size_t>(SphereVariant::count)>
      sphere_programs_;
  ShaderProgram mesh_program_;
  ShaderProgram flat_program_;
  GLuint quad_vao_ = 0, quad_vbo_ = 0;
  GLuint flat_vao_ = 0, flat_vbo_ = 0;
  GLuint mesh_vao_ = 0, mesh_vbo_ = 0, mesh_ibo_ = 0;
  GLsizei mesh_index_count_ = 0;
  std::unique_ptr<Overlay> overlay_;  // made on first use: ImGui's setup costs time
  std::vector<FieldTexture> fields_;
  std::uint64_t bakes_ = 0;
  bool interactive_ = false;
};

}  // namespace riemlab::render
