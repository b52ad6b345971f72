// Engine objects on S^2 turned into render primitives for the figures: curves, markers, labels,
// tangent planes and arrows, a Gaussian's log-density as a heatmap term, and a field sampled over
// the sphere. Shared by every figure on S^2.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scenes/sphere_curves.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/manifold/sphere2.hpp"
#include "render/scene.hpp"

namespace riemlab::figures {

// The colours of the figures (the paper's where its text names them).
namespace palette {
inline const render::Color black = render::rgba(0.05f, 0.05f, 0.05f);
inline const render::Color gray = render::rgba(0.45f, 0.45f, 0.47f);
inline const render::Color light_gray = render::rgba(0.7f, 0.7f, 0.72f);
inline const render::Color dark_gray = render::rgba(0.25f, 0.25f, 0.27f);
inline const render::Color red = render::rgba(0.85f, 0.12f, 0.1f);
inline const render::Color blue = render::rgba(0.1f, 0.3f, 0.85f);
inline const render::Color green = render::rgba(0.1f, 0.6f, 0.2f);
inline const render::Color yellow = render::rgba(0.98f, 0.8f, 0.05f);
inline const render::Color orange = render::rgba(0.95f, 0.5f, 0.05f);
inline const render::Color purple = render::rgba(0.55f, 0.2f, 0.7f);
inline const render::Color white = render::rgba(1.0f, 1.0f, 1.0f);
}  // namespace palette

Eigen::Vector3f to_float(const Eigen::Vector3d& x);

// Geodesic arcs Exp_a(t Log_a(b)), covariance contours on tangent planes (the paper draws
// Gaussians so: "visualized on their tangent spaces", Fig. 3) and mapped onto the sphere: the
// scene files' own curves, scenes/sphere_curves.hpp.
inline std::vector<Eigen::Vector3f> geodesic_arc(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                 int segments = 64) {
  return scenes::geodesic(a, b, segments + 1);
}
inline std::vector<Eigen::Vector3f> tangent_ellipse(const Gaussian<S2>& g, double k = 1.0) {
  return scenes::tangent_contour(g, k);
}
inline std::vector<Eigen::Vector3f> sphere_ellipse(const Gaussian<S2>& g, double k = 1.0,
                                                   int samples = 96) {
  return scenes::sphere_contour(g, k, samples);
}

// The point of T_g at tangent coordinates v, in world coordinates: g + B v.
Eigen::Vector3d tangent_point(const Eigen::Vector3d& g, const Eigen::Vector2d& v);

render::Polyline polyline(std::vector<Eigen::Vector3f> points, const render::Color& color,
                          float width, bool dashed = false, bool closed = false);
render::Marker marker(const Eigen::Vector3d& at, const render::Color& color, float size,
                      render::MarkerShape shape = render::MarkerShape::disc);
// A label of a point, placed automatically next to it (clear of other labels, markers and lines;
// render/label_layout.hpp). The text may use sub- and superscripts: "μ_{A,b}".
render::Label label(const std::string& text, const Eigen::Vector3d& at, float size = 20.0f,
                    const render::Color& color = palette::black);
// A label at a pixel position of the panel (titles), never hidden.
render::Label pixel_label(const std::string& text, float x, float y, float size = 20.0f);
render::TangentPlane tangent_plane(const Eigen::Vector3d& g, double half_size);

// An arrow in world space from `from` along `vector`: a shaft and a disc at the tip.
void add_arrow(render::Scene& scene, const Eigen::Vector3d& from, const Eigen::Vector3d& vector,
               const render::Color& color, float width = 4.0f, bool dashed = false);

// A Gaussian's log-density as a heatmap term: constant - 1/2 Log_mu(x)^T Lambda Log_mu(x).
render::FieldTerm field_term(const Gaussian<S2>& g, double constant);

// A scalar field on S^2 sampled on a near-uniform (Fibonacci) set of points.
struct SphereSamples {
  double min = 0.0, max = 0.0, median = 0.0;
  Eigen::Vector3d argmax = Eigen::Vector3d::UnitZ();
  int count = 0;
};
// count near-uniform points of S^2 (a Fibonacci lattice, pole to pole).
std::vector<Eigen::Vector3d> fibonacci_sphere(int count = 20000);
// The summary of values[i] = f(points[i]), where -infinity marks a point without a value (a cut
// locus), from a batch evaluation.
SphereSamples summarise_samples(std::span<const Eigen::Vector3d> points,
                                std::span<const double> values);

}  // namespace riemlab::figures
