// CPU tessellation of the primitives that have a size in pixels (or a world width) into clip-space
// triangles for shaders/flat.vert: wide polylines (miter joins, dashes), markers, tangent-plane
// patches and frame axes. Tessellated per frame with the camera, so widths are exact in pixels
// and nothing depends on glLineWidth.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "render/camera.hpp"
#include "render/scene.hpp"

namespace riemlab::render {

struct FlatVertex {
  Eigen::Vector4f clip;
  Eigen::Vector4f color;
};

// Projects with one camera and viewport. Points are pulled towards the eye by `lift` world units
// along their own view ray before their depth is taken: the pixel they land on does not change,
// and lines and markers drawn on the sphere win the depth test against its surface.
class FlatBatch {
 public:
  FlatBatch(const Camera& camera, const Viewport& viewport);

  void add_polyline(const Polyline& line, float lift);
  void add_marker(const Marker& marker, float lift);
  void add_plane_fill(const TangentPlane& plane, float lift);
  void add_frame(const Frame& frame, float lift);

  const std::vector<FlatVertex>& vertices() const { return vertices_; }
  bool empty() const { return vertices_.empty(); }
  void clear() { vertices_.clear(); }

 private:
  struct Projected {
    Eigen::Vector2d pixel;  // x right, y down
    double z = 0.0, w = 1.0;  // clip z and w
    bool visible = false;     // in front of the eye
  };
  Projected project(const Eigen::Vector3f& world, float lift) const;
  Eigen::Vector4f to_clip(const Eigen::Vector2d& pixel, double z, double w) const;
  double pixels_per_world(double w) const;  // at clip w (perspective) or anywhere (ortho)
  // A solid pixel-space strip through consecutive visible points (widths are half-widths).
  void add_strip(const std::vector<Projected>& points, const std::vector<double>& half_widths,
                 bool closed, const Color& color);
  void add_triangle(const FlatVertex& a, const FlatVertex& b, const FlatVertex& c);

  Camera camera_;
  Viewport viewport_;
  Eigen::Matrix4d view_projection_;
  Eigen::Vector3d eye_;
  std::vector<FlatVertex> vertices_;
};

// The lines and markers of a scene (polylines, markers, frame axes, tangent-plane borders), each
// into `opaque` or `translucent` by its alpha: what the Renderer draws of them.
void add_scene_lines(const Scene& scene, float lift, FlatBatch& opaque, FlatBatch& translucent);

}  // namespace riemlab::render
