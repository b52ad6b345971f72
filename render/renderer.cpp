#include "render/renderer.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "render/flat_batch.hpp"
#include "render/overlay.hpp"
#include "render/sphere_mesh.hpp"

namespace riemlab::render {
namespace {

constexpr int kEllipsoidMeshLevels = 3;  // 1,280 triangles

Eigen::Vector3f light_direction(const Camera& camera) {
  // From behind the viewer, above and to the left.
  return (-camera.forward() + 0.8 * camera.up() - 0.5 * camera.right()).normalized().cast<float>();
}

// Lift towards the eye of lines and markers drawn on the sphere (see FlatBatch).
float surface_lift(const Camera& camera) {
  return static_cast<float>(camera.orthographic ? 0.01 * camera.ortho_height
                                                : 0.004 * camera.distance);
}

// Clip positions of a quad that covers the unit sphere's image (two triangles).
std::vector<Eigen::Vector4f> sphere_cover(const Camera& camera, const Viewport& viewport) {
  const std::vector<Eigen::Vector4f> full_screen = {
      {-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  Eigen::Vector3d axis, u, v;
  double half = 0.0;
  if (camera.orthographic) {
    axis = camera.forward();
    u = camera.right();
    v = camera.up();
    half = 1.0;
  } else {
    const Eigen::Vector3d to_center = -camera.eye();
    const double d = to_center.norm();
    if (d <= 1.05) return full_screen;
    axis = to_center / d;
    u = axis.unitOrthogonal();
    v = axis.cross(u);
    // The cone from the eye tangent to the sphere, cut at the sphere's centre: radius d / sqrt(d^2 - 1).
    half = d / std::sqrt(d * d - 1.0);
  }
  half *= 1.06;  // room for the anti-aliased rim
  const Eigen::Matrix4d vp = camera.view_projection(viewport);
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::Vector4f corner[4];
  const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector4d clip = vp * (c + half * (su[k] * u + sv[k] * v)).homogeneous();
    if (clip.w() <= camera.near_plane() * 0.5) return full_screen;
    // Keep the quad's depth inside the clip volume; sphere.frag writes the real depth.
    corner[k] = Eigen::Vector4f(static_cast<float>(clip.x()), static_cast<float>(clip.y()), 0.0f,
                                static_cast<float>(clip.w()));
  }
  return {corner[0], corner[1], corner[2], corner[0], corner[2], corner[3]};
}

void upload(const GlFunctions& gl, GLuint vbo, const void* data, std::size_t bytes) {
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
}

}  // namespace

Renderer::Renderer(const GlFunctions& gl)
    : gl_(gl),
      mesh_program_(gl, shader_file("mesh.vert"), shader_file("mesh.frag")),
      flat_program_(gl, shader_file("flat.vert"), shader_file("flat.frag")) {
  // Sphere cover quad: clip positions only.
  gl.GenVertexArrays(1, &quad_vao_);
  gl.GenBuffers(1, &quad_vbo_);
  gl.BindVertexArray(quad_vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, quad_vbo_);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector4f), nullptr);

  // Flat triangles: clip position + colour.
  gl.GenVertexArrays(1, &flat_vao_);
  gl.GenBuffers(1, &flat_vbo_);
  gl.BindVertexArray(flat_vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, flat_vbo_);
  static_assert(sizeof(FlatVertex) == 8 * sizeof(float));
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(FlatVertex), nullptr);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(FlatVertex),
                         reinterpret_cast<const void*>(4 * sizeof(float)));

  // The unit sphere mesh for ellipsoids: positions are also normals.
  const SphereMesh& mesh = cached_sphere_mesh(kEllipsoidMeshLevels);
  gl.GenVertexArrays(1, &mesh_vao_);
  gl.GenBuffers(1, &mesh_vbo_);
  gl.GenBuffers(1, &mesh_ibo_);
  gl.BindVertexArray(mesh_vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, mesh_vbo_);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.positions.size() * sizeof(Eigen::Vector3f)),
                mesh.positions.data(), GL_STATIC_DRAW);
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ibo_);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                static_cast<GLsizeiptr>(mesh.triangles.size() * 3 * sizeof(std::uint32_t)),
                mesh.triangles.data(), GL_STATIC_DRAW);
  mesh_index_count_ = static_cast<GLsizei>(mesh.triangles.size() * 3);
  gl.BindVertexArray(0);
}

const ShaderProgram& Renderer::sphere_program(int terms) {
  if (terms < 0 || terms > kMaxFieldTerms) {
    throw std::invalid_argument("heatmap: at most " + std::to_string(kMaxFieldTerms) +
                                " field terms, got " + std::to_string(terms));
  }
  auto& program = sphere_programs_[static_cast<std::size_t>(terms)];
  if (!program) {
    ShaderSource fragment = shader_file("sphere.frag");
    const std::size_t line_end = fragment.text.find('\n');  // after "#version ..."
    fragment.text.insert(line_end + 1, "#define TERM_COUNT " + std::to_string(terms) + "\n");
    program = std::make_unique<ShaderProgram>(gl_, shader_file("sphere.vert"), fragment);
  }
  return *program;
}

Renderer::~Renderer() {
  overlay_.reset();
  const GLuint vaos[] = {quad_vao_, flat_vao_, mesh_vao_};
  gl_.DeleteVertexArrays(3, vaos);
  const GLuint buffers[] = {quad_vbo_, flat_vbo_, mesh_vbo_, mesh_ibo_};
  gl_.DeleteBuffers(4, buffers);
}

void Renderer::draw(const Scene& scene, const Camera& camera, const Viewport& viewport) {
  const GlFunctions& gl = gl_;
  gl.Viewport(0, 0, viewport.width, viewport.height);
  gl.Disable(GL_SCISSOR_TEST);
  gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.DepthMask(GL_TRUE);
  const Color& bg = scene.background;
  gl.ClearColor(bg[0], bg[1], bg[2], bg[3]);
  gl.ClearDepth(1.0);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_BLEND);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  const float lift = surface_lift(camera);
  const bool sphere_opaque = scene.sphere.color.w() >= 1.0f;
  FlatBatch opaque(camera, viewport), translucent(camera, viewport);
  add_scene_lines(scene, lift, opaque, translucent);

  // Opaque surfaces, then opaque lines and markers.
  if (scene.sphere.visible && sphere_opaque) draw_sphere(scene.sphere, camera, viewport, false);
  for (const Ellipsoid& e : scene.ellipsoids) {
    if (e.color.w() >= 1.0f) draw_ellipsoid(e, camera, viewport);
  }
  draw_flat(opaque, true);
  gl.DepthMask(GL_TRUE);

  // Translucent surfaces without depth writes, back to front by the distance of their centres
  // from the eye: the sphere, tangent planes, ellipsoids. Then translucent lines and markers.
  struct Translucent {
    double distance;
    int kind;  // 0 sphere, 1 plane, 2 ellipsoid
    std::size_t index;
  };
  std::vector<Translucent> order;
  const Eigen::Vector3d eye = camera.eye();
  const auto distance = [&](const Eigen::Vector3f& p) {
    return camera.orthographic ? p.cast<double>().dot(camera.forward())
                               : (p.cast<double>() - eye).norm();
  };
  if (scene.sphere.visible && !sphere_opaque) order.push_back({distance(Eigen::Vector3f::Zero()), 0, 0});
  for (std::size_t i = 0; i < scene.tangent_planes.size(); ++i) {
    order.push_back({distance(scene.tangent_planes[i].center), 1, i});
  }
  for (std::size_t i = 0; i < scene.ellipsoids.size(); ++i) {
    if (scene.ellipsoids[i].color.w() < 1.0f) order.push_back({distance(scene.ellipsoids[i].center), 2, i});
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const Translucent& a, const Translucent& b) { return a.distance > b.distance; });
  gl.DepthMask(GL_FALSE);
  for (const Translucent& t : order) {
    if (t.kind == 0) {
      draw_sphere(scene.sphere, camera, viewport, false);
    } else if (t.kind == 1) {
      FlatBatch plane(camera, viewport);
      plane.add_plane_fill(scene.tangent_planes[t.index], lift);
      draw_flat(plane, false);
    } else {
      draw_ellipsoid(scene.ellipsoids[t.index], camera, viewport);
    }
  }
  draw_flat(translucent, false);
  gl.DepthMask(GL_TRUE);

  if (Overlay::needed(scene)) {
    if (!overlay_) overlay_ = std::make_unique<Overlay>(gl_);
    overlay_->draw(scene, camera, viewport);
  }
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

void Renderer::draw_field_values(const Scene& scene, const Camera& camera,
                                 const Viewport& viewport) {
  if (!scene.sphere.heatmap) throw std::logic_error("draw_field_values: the sphere has no heatmap");
  const GlFunctions& gl = gl_;
  gl.Viewport(0, 0, viewport.width, viewport.height);
  gl.DepthMask(GL_TRUE);
  const float nan[4] = {std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f, 0.0f};
  gl.ClearBufferfv(GL_COLOR, 0, nan);
  gl.ClearDepth(1.0);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LEQUAL);
  gl.Disable(GL_BLEND);
  draw_sphere(scene.sphere, camera, viewport, true);
  gl.Enable(GL_BLEND);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
}

void Renderer::draw_sphere(const SphereSurface& sphere, const Camera& camera,
                           const Viewport& viewport, bool raw_values) {
  const GlFunctions& gl = gl_;
  const std::size_t term_count = sphere.heatmap ? sphere.heatmap->field.terms.size() : 0;
  if (term_count > static_cast<std::size_t>(kMaxFieldTerms)) {
    throw std::invalid_argument("heatmap: at most 16 field terms, got " +
                                std::to_string(term_count));
  }
  const ShaderProgram& p = sphere_program(static_cast<int>(term_count));
  p.use();
  const Eigen::Vector3f eye = camera.eye().cast<float>();
  const Eigen::Vector3f forward = camera.forward().cast<float>();
  const Eigen::Vector3f right = camera.right().cast<float>();
  const Eigen::Vector3f up = camera.up().cast<float>();
  const float aspect = static_cast<float>(viewport.aspect());
  const float tan_half = static_cast<float>(std::tan(camera.fov_deg * std::numbers::pi / 360.0));
  const Eigen::Vector2f half_extent =
      camera.orthographic
          ? Eigen::Vector2f(static_cast<float>(camera.ortho_height / 2.0) * aspect,
                            static_cast<float>(camera.ortho_height / 2.0))
          : Eigen::Vector2f(tan_half * aspect, tan_half);
  gl.Uniform2f(p.uniform("u_viewport"), static_cast<float>(viewport.width),
               static_cast<float>(viewport.height));
  gl.Uniform3f(p.uniform("u_eye"), eye.x(), eye.y(), eye.z());
  gl.Uniform3f(p.uniform("u_forward"), forward.x(), forward.y(), forward.z());
  gl.Uniform3f(p.uniform("u_right"), right.x(), right.y(), right.z());
  gl.Uniform3f(p.uniform("u_up"), up.x(), up.y(), up.z());
  gl.Uniform2f(p.uniform("u_half_extent"), half_extent.x(), half_extent.y());
  gl.Uniform1i(p.uniform("u_orthographic"), camera.orthographic ? 1 : 0);
  // ndc z as a function of the depth d along the view axis (d > 0 in front of the eye).
  const double n = camera.near_plane(), f = camera.far_plane();
  if (camera.orthographic) {
    gl.Uniform3f(p.uniform("u_depth_coeffs"), static_cast<float>(-(f + n) / (f - n)),
                 static_cast<float>(2.0 / (f - n)), 1.0f);
  } else {
    gl.Uniform3f(p.uniform("u_depth_coeffs"), static_cast<float>((f + n) / (f - n)),
                 static_cast<float>(-2.0 * f * n / (f - n)), 0.0f);
  }
  gl.Uniform1f(p.uniform("u_pixel_angle"), 2.0f * tan_half / static_cast<float>(viewport.height));
  gl.Uniform1f(p.uniform("u_pixel_size"),
               static_cast<float>(camera.ortho_height / viewport.height));
  const Eigen::Vector3f light = light_direction(camera);
  gl.Uniform3f(p.uniform("u_light_dir"), light.x(), light.y(), light.z());
  gl.Uniform4f(p.uniform("u_color"), sphere.color[0], sphere.color[1], sphere.color[2],
               sphere.color[3]);
  gl.Uniform1i(p.uniform("u_output_value"), raw_values ? 1 : 0);

  int count = 0;
  if (sphere.heatmap) {
    const Heatmap& h = *sphere.heatmap;
    const auto& terms = h.field.terms;
    count = static_cast<int>(terms.size());
    std::vector<float> rotations, precisions, constants;
    for (const FieldTerm& t : terms) {
      const Eigen::Matrix3f rt = t.rotation.transpose();
      rotations.insert(rotations.end(), rt.data(), rt.data() + 9);
      precisions.insert(precisions.end(), t.precision.data(), t.precision.data() + 4);
      constants.push_back(t.constant);
    }
    if (count > 0) {
      gl.UniformMatrix3fv(p.uniform("u_rotation_t"), count, GL_FALSE, rotations.data());
      gl.UniformMatrix2fv(p.uniform("u_precision"), count, GL_FALSE, precisions.data());
      gl.Uniform1fv(p.uniform("u_constant"), count, constants.data());
    }
    gl.Uniform1i(p.uniform("u_log_sum_exp"), h.field.combine == FieldCombine::log_sum_exp ? 1 : 0);
    gl.Uniform1i(p.uniform("u_colormap"), h.colormap == Colormap::viridis ? 1 : 0);
    gl.Uniform2f(p.uniform("u_range"), h.low, h.high);
  }

  const std::vector<Eigen::Vector4f> quad = sphere_cover(camera, viewport);
  gl.BindVertexArray(quad_vao_);
  upload(gl, quad_vbo_, quad.data(), quad.size() * sizeof(Eigen::Vector4f));
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(quad.size()));
}

void Renderer::draw_ellipsoid(const Ellipsoid& e, const Camera& camera, const Viewport& viewport) {
  const GlFunctions& gl = gl_;
  const ShaderProgram& p = mesh_program_;
  p.use();
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model.block<3, 3>(0, 0) = e.transform;
  model.block<3, 1>(0, 3) = e.center;
  const Eigen::Matrix3f normal_matrix = e.transform.inverse().transpose();
  const Eigen::Matrix4f vp = camera.view_projection(viewport).cast<float>();
  gl.UniformMatrix4fv(p.uniform("u_model"), 1, GL_FALSE, model.data());
  gl.UniformMatrix3fv(p.uniform("u_normal_matrix"), 1, GL_FALSE, normal_matrix.data());
  gl.UniformMatrix4fv(p.uniform("u_view_proj"), 1, GL_FALSE, vp.data());
  gl.Uniform4f(p.uniform("u_color"), e.color[0], e.color[1], e.color[2], e.color[3]);
  const Eigen::Vector3f light = light_direction(camera);
  gl.Uniform3f(p.uniform("u_light_dir"), light.x(), light.y(), light.z());
  const Eigen::Vector3f eye = camera.eye().cast<float>();
  gl.Uniform3f(p.uniform("u_eye"), eye.x(), eye.y(), eye.z());
  const bool translucent = e.color.w() < 1.0f;
  if (translucent) {
    // Only the front faces, so the back of the shell does not darken the colour twice.
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
  }
  gl.BindVertexArray(mesh_vao_);
  gl.DrawElements(GL_TRIANGLES, mesh_index_count_, GL_UNSIGNED_INT, nullptr);
  if (translucent) gl.Disable(GL_CULL_FACE);
}

void Renderer::draw_flat(const FlatBatch& batch, bool write_depth) {
  if (batch.empty()) return;
  const GlFunctions& gl = gl_;
  flat_program_.use();
  gl.DepthMask(write_depth ? GL_TRUE : GL_FALSE);
  gl.BindVertexArray(flat_vao_);
  upload(gl, flat_vbo_, batch.vertices().data(), batch.vertices().size() * sizeof(FlatVertex));
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(batch.vertices().size()));
}

}  // namespace riemlab::render
