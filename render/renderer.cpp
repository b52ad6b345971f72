#include "render/renderer.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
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

// Clip positions of triangles that cover the unit sphere's image: a polygon of kCoverSides sides
// round the cone of rays that meet the sphere, cut at its centre (a square would leave a fifth of
// its pixels to be shaded and discarded).
constexpr int kCoverSides = 32;
std::vector<Eigen::Vector4f> sphere_cover(const Camera& camera, const Viewport& viewport) {
  const std::vector<Eigen::Vector4f> full_screen = {
      {-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  Eigen::Vector3d axis, u, v;
  double radius = 0.0;
  if (camera.orthographic) {
    axis = camera.forward();
    u = camera.right();
    v = camera.up();
    radius = 1.0;
  } else {
    const Eigen::Vector3d to_center = -camera.eye();
    const double d = to_center.norm();
    if (d <= 1.05) return full_screen;
    axis = to_center / d;
    u = axis.unitOrthogonal();
    v = axis.cross(u);
    // The cone from the eye tangent to the sphere, cut at the sphere's centre: radius d / sqrt(d^2 - 1).
    radius = d / std::sqrt(d * d - 1.0);
  }
  radius *= 1.06;  // room for the anti-aliased rim
  const double corner_radius = radius / std::cos(std::numbers::pi / kCoverSides);  // circumscribed
  const Eigen::Matrix4d vp = camera.view_projection(viewport);
  std::vector<Eigen::Vector4f> corner(kCoverSides);
  for (int k = 0; k < kCoverSides; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kCoverSides;
    const Eigen::Vector3d p = corner_radius * (std::cos(a) * u + std::sin(a) * v);
    const Eigen::Vector4d clip = vp * p.homogeneous();
    if (clip.w() <= camera.near_plane() * 0.5) return full_screen;
    // Keep the polygon's depth inside the clip volume; sphere.frag writes the real depth.
    corner[static_cast<std::size_t>(k)] =
        Eigen::Vector4f(static_cast<float>(clip.x()), static_cast<float>(clip.y()), 0.0f,
                        static_cast<float>(clip.w()));
  }
  std::vector<Eigen::Vector4f> triangles;  // a fan from corner 0
  for (std::size_t k = 1; k + 1 < corner.size(); ++k) {
    triangles.insert(triangles.end(), {corner[0], corner[k], corner[k + 1]});
  }
  return triangles;
}

void upload(const GlFunctions& gl, GLuint vbo, const void* data, std::size_t bytes) {
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STREAM_DRAW);
}

bool same_field(const SphereField& a, const SphereField& b) {
  if (a.combine != b.combine || a.terms.size() != b.terms.size()) return false;
  for (std::size_t k = 0; k < a.terms.size(); ++k) {
    const FieldTerm &s = a.terms[k], &t = b.terms[k];
    if (s.rotation != t.rotation || s.precision != t.precision || s.constant != t.constant)
      return false;
  }
  return true;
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

Renderer::FieldTexture& Renderer::field_texture(const SphereField& field) {
  // The full bake if there is one, else (interactive) a draft, else a new bake.
  const int face_size = interactive_ ? kDraftFieldFaceSize : kFieldFaceSize;
  for (const int wanted : {kFieldFaceSize, face_size}) {
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      if (fields_[i].grid.face_size != wanted || !same_field(fields_[i].field, field)) continue;
      std::rotate(fields_.begin() + static_cast<std::ptrdiff_t>(i),
                  fields_.begin() + static_cast<std::ptrdiff_t>(i) + 1, fields_.end());
      return fields_.back();
    }
  }
  FieldTexture entry;
  if (fields_.size() >= kCachedFields) {  // reuse the least recently used one's texture
    entry.texture = fields_.front().texture;
    fields_.erase(fields_.begin());
  } else {
    gl_.GenTextures(1, &entry.texture);
  }
  entry.field = field;
  entry.grid = bake_field(field, face_size);
  ++bakes_;
  gl_.BindTexture(GL_TEXTURE_2D, entry.texture);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, entry.grid.width, entry.grid.height, 0, GL_RED,
                 GL_FLOAT, entry.grid.values.data());
  // Bilinear filtering of the values; no mipmaps (a texel is about 3 pixels of a 1024-pixel view,
  // 8 of a draft's).
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  fields_.push_back(std::move(entry));
  return fields_.back();
}

const ShaderProgram& Renderer::sphere_program(SphereVariant variant, bool orthographic) {
  auto& program = sphere_programs_[2 * static_cast<std::size_t>(variant) + (orthographic ? 1 : 0)];
  if (!program) {
    const int v = static_cast<int>(variant), heatmap = v - static_cast<int>(SphereVariant::paper);
    std::string defines = orthographic ? "#define ORTHOGRAPHIC 1\n" : "";
    if (variant == SphereVariant::values) {
      defines += "#define FIELD 1\n#define OUTPUT_VALUE 1\n";
    } else if (heatmap >= 0) {
      defines += "#define FIELD 1\n#define COLORMAP " + std::to_string(heatmap % 2) +
                "\n#define CONTOURS " + std::to_string(heatmap / 2) + "\n";
    }
    ShaderSource fragment = shader_file("sphere.frag");
    fragment.text.insert(fragment.text.find('\n') + 1, defines);  // after "#version ..."
    program = std::make_unique<ShaderProgram>(gl_, shader_file("sphere.vert"), fragment);
  }
  return *program;
}

const FieldGrid& Renderer::field_grid(const SphereField& field) { return field_texture(field).grid; }

Renderer::~Renderer() {
  overlay_.reset();
  for (const FieldTexture& f : fields_) gl_.DeleteTextures(1, &f.texture);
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

namespace {

// sphere.frag's view: the rays of its pixels, the eye, the depth mapping and a pixel's footprint.
void set_view_uniforms(const GlFunctions& gl, const ShaderProgram& p, const Camera& camera,
                       const Viewport& viewport) {
  // The ray of pixel position p (gl_FragCoord, from the viewport's lower left corner) in
  // sphere.frag: ray + p.x ray_dx + p.y ray_dy, from the eye (perspective, a direction with unit
  // component along forward) or along forward (orthographic, a point of the eye's plane).
  const Eigen::Vector3d eye = camera.eye(), forward = camera.forward();
  const Eigen::Vector3d right = camera.right(), up = camera.up();
  const double half_h = camera.orthographic ? camera.ortho_height / 2.0
                                            : std::tan(camera.fov_deg * std::numbers::pi / 360.0);
  const double half_w = half_h * viewport.aspect();
  const Eigen::Vector3d ray = (camera.orthographic ? eye : forward) - half_w * right - half_h * up;
  const Eigen::Vector3d ray_dx = (2.0 * half_w / viewport.width) * right;
  const Eigen::Vector3d ray_dy = (2.0 * half_h / viewport.height) * up;
  const auto uniform3 = [&](const char* name, const Eigen::Vector3d& v) {
    gl.Uniform3f(p.uniform(name), static_cast<float>(v.x()), static_cast<float>(v.y()),
                 static_cast<float>(v.z()));
  };
  uniform3("u_ray", ray);
  uniform3("u_ray_dx", ray_dx);
  uniform3("u_ray_dy", ray_dy);
  uniform3("u_eye", eye);
  uniform3("u_forward", forward);
  // Window depth (glDepthRange 0..1) of the depth t along the view axis: 1/2 + ndc z / 2.
  const double n = camera.near_plane(), f = camera.far_plane();
  if (camera.orthographic) {
    gl.Uniform2f(p.uniform("u_depth"), static_cast<float>(0.5 - 0.5 * (f + n) / (f - n)),
                 static_cast<float>(1.0 / (f - n)));
  } else {
    gl.Uniform2f(p.uniform("u_depth"), static_cast<float>(0.5 + 0.5 * (f + n) / (f - n)),
                 static_cast<float>(-f * n / (f - n)));
  }
  // World size of a pixel at the sphere (perspective: at the distance of its rim).
  const double footprint =
      camera.orthographic
          ? camera.ortho_height / viewport.height
          : 2.0 * std::tan(camera.fov_deg * std::numbers::pi / 360.0) / viewport.height *
                std::sqrt(std::max(camera.eye().squaredNorm() - 1.0, 1e-6));
  gl.Uniform1f(p.uniform("u_footprint"), static_cast<float>(footprint));
}

}  // namespace

void Renderer::draw_sphere(const SphereSurface& sphere, const Camera& camera,
                           const Viewport& viewport, bool raw_values) {
  const GlFunctions& gl = gl_;
  if (sphere.heatmap && sphere.heatmap->field.terms.size() > static_cast<std::size_t>(kMaxFieldTerms)) {
    throw std::invalid_argument("heatmap: at most " + std::to_string(kMaxFieldTerms) +
                                " field terms, got " +
                                std::to_string(sphere.heatmap->field.terms.size()));
  }
  if (sphere.heatmap && sphere.heatmap->colormap == Colormap::diverging) {
    throw std::invalid_argument("heatmap: colour map 'diverging' is for a chart's matrix; a heatmap takes "
                                "'paper' or 'viridis'");
  }
  // Bake (or find) the field before the program is bound: the bake's upload binds a texture.
  const FieldTexture* field = sphere.heatmap ? &field_texture(sphere.heatmap->field) : nullptr;
  SphereVariant variant = SphereVariant::plain;
  if (raw_values) {
    variant = SphereVariant::values;
  } else if (field != nullptr) {
    const bool viridis = sphere.heatmap->colormap == Colormap::viridis;
    const bool contours = sphere.heatmap->contour_levels > 0;
    variant = static_cast<SphereVariant>(static_cast<int>(SphereVariant::paper) +
                                         (viridis ? 1 : 0) + (contours ? 2 : 0));
  }
  const ShaderProgram& p = sphere_program(variant, camera.orthographic);
  p.use();
  set_view_uniforms(gl, p, camera, viewport);
  const Eigen::Vector3f light = light_direction(camera);
  gl.Uniform3f(p.uniform("u_light_dir"), light.x(), light.y(), light.z());
  gl.Uniform4f(p.uniform("u_color"), sphere.color[0], sphere.color[1], sphere.color[2],
               sphere.color[3]);
  if (field != nullptr) {
    const Heatmap& h = *sphere.heatmap;
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, field->texture);
    gl.Uniform1i(p.uniform("u_field"), 0);
    gl.Uniform1f(p.uniform("u_face_size"), static_cast<float>(field->grid.face_size));
    gl.Uniform2f(p.uniform("u_atlas_scale"), 1.0f / static_cast<float>(field->grid.width),
                 1.0f / static_cast<float>(field->grid.height));
    const double scale = 1.0 / std::max(static_cast<double>(h.high) - h.low, 1e-30);
    gl.Uniform2f(p.uniform("u_range"), static_cast<float>(scale), static_cast<float>(-h.low * scale));
    gl.Uniform1f(p.uniform("u_contour_levels"), static_cast<float>(std::max(0, h.contour_levels)));
    gl.Uniform4f(p.uniform("u_contour_color"), h.contour_color[0], h.contour_color[1],
                 h.contour_color[2], h.contour_color[3]);
    gl.Uniform1f(p.uniform("u_contour_width"), h.contour_width);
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
