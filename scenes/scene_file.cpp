#include "scenes/scene_file.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

#include "scenes/camera_json.hpp"
#include "scenes/chart_json.hpp"
#include "scenes/scene_limits.hpp"
#include "scenes/sphere_curves.hpp"
#include "engine/errors.hpp"
#include "engine/typed/product.hpp"
#include "engine/linalg/symmetric_eigen.hpp"
#include "engine/manifold/euclidean.hpp"

namespace riemlab::scenes {
namespace {

using render::rgba;

// Default colours of Gaussians, by their index in the file: dark tones that stay visible on both
// colour maps.
const std::array<render::Color, 6> kPalette = {rgba(0.05f, 0.05f, 0.05f), rgba(0.55f, 0.0f, 0.55f),
                                               rgba(0.0f, 0.4f, 0.15f),   rgba(0.45f, 0.25f, 0.0f),
                                               rgba(0.0f, 0.25f, 0.55f),  rgba(0.5f, 0.5f, 0.5f)};

// Runs `body`; an engine error (invalid mean, covariance, ...) is re-thrown with the path of the
// member it came from.
template <class F>
auto with_path(const json::Value& at, F&& body) {
  try {
    return body();
  } catch (const riemlab::Error& e) {
    if (dynamic_cast<const json::ParseError*>(&e) != nullptr) throw;
    fail(at, e.what());
  }
}

// read_covariance (json_fields.hpp) with its error as the scene file's; its message names the
// path already.
Eigen::MatrixXd scene_covariance(const json::Value& v, int d, std::string_view what) {
  try {
    return read_covariance(v, d, what);
  } catch (const riemlab::Error& e) {
    throw SceneFileError(e.what());
  }
}

class Builder {
 public:
  SceneFile build(const json::Value& doc) {
    check_members(doc, {"description", "size", "camera", "background", "sphere", "gaussians",
                        "geodesics", "points", "polylines", "frames", "ellipsoids", "labels",
                        "charts"});
    // Counts first: a file beyond a limit is refused before any work.
    const std::pair<const char*, long long> counted[] = {
        {"gaussians", kMaxGaussians},     {"geodesics", render::kMaxPolylines},
        {"points", render::kMaxMarkers},  {"polylines", render::kMaxPolylines},
        {"frames", render::kMaxFrames},   {"ellipsoids", render::kMaxEllipsoids},
        {"labels", render::kMaxLabels},   {"charts", render::kMaxCharts}};
    for (const auto& [name, limit] : counted) {
      if (const auto* v = doc.find(name)) read_array(*v, limit);
    }
    if (const auto* v = doc.find("size")) {
      const auto s = v->numbers(2);
      const auto ok = [](double x) { return x >= 1 && x <= render::kMaxImageSide && std::floor(x) == x; };
      if (!ok(s[0]) || !ok(s[1])) {
        fail(*v, "expected [width, height], integers in [1, " + std::to_string(render::kMaxImageSide) + "]");
      }
      if (s[0] * s[1] > static_cast<double>(render::kMaxImagePixels)) {
        fail(*v, "an image of " + format(s[0] * s[1]) + " pixels, at most " +
                     std::to_string(render::kMaxImagePixels) + " (e.g. 4096x4096)");
      }
      out_.size = {static_cast<int>(s[0]), static_cast<int>(s[1])};
    }
    if (const auto* v = doc.find("camera")) scene().camera = camera_from_json(*v);
    if (const auto* v = doc.find("background")) scene().background = read_color(*v);
    if (const auto* v = doc.find("gaussians")) {
      for (const json::Value& g : v->as_array()) gaussian(g, gaussian_index_++);
    }
    if (const auto* v = doc.find("sphere")) sphere(*v);
    if (const auto* v = doc.find("geodesics")) for (const auto& g : v->as_array()) geodesic_arc(g);
    if (const auto* v = doc.find("points")) for (const auto& p : v->as_array()) point(p);
    if (const auto* v = doc.find("polylines")) for (const auto& p : v->as_array()) polyline(p);
    if (const auto* v = doc.find("frames")) for (const auto& f : v->as_array()) frame(f);
    if (const auto* v = doc.find("ellipsoids")) for (const auto& e : v->as_array()) ellipsoid(e);
    if (const auto* v = doc.find("labels")) for (const auto& l : v->as_array()) label(l);
    if (const auto* v = doc.find("charts"))
      for (const auto& c : v->as_array()) scene().charts.push_back(chart_from_json(c));
    // What the primitives add up to (line points over all polylines, ...), and anything a reader
    // above let through.
    check_drawable(scene());
    return std::move(out_);
  }

 private:
  render::Scene& scene() { return out_.scene; }

  const Gaussian<Sphere2>& named(const json::Value& name) {
    const std::string n = name.string();
    const auto it = out_.gaussians.find(n);
    if (it == out_.gaussians.end()) fail(name, "no Gaussian named '" + n + "' is defined above");
    return it->second;
  }

  // A point of S^2 given as [x, y, z] or as the name of a Gaussian (its mean).
  Eigen::Vector3d sphere_point(const json::Value& v) {
    if (v.is_string()) return named(v).mean();
    return read_unit_vector(v);
  }

  // A point of R^3 given as [x, y, z] or as the name of a Gaussian (its mean).
  Eigen::Vector3d any_point(const json::Value& v) {
    if (v.is_string()) return named(v).mean();
    return read_position(v);
  }

  // Points are added to polylines through here, so that a file is refused as soon as its lines
  // exceed the limit, before they are built.
  void count_line_points(const json::Value& at, long long n) {
    line_points_ += n;
    if (line_points_ > render::kMaxLinePoints) {
      fail(at, "the scene's lines reach " + std::to_string(line_points_) + " points, at most " +
                   std::to_string(render::kMaxLinePoints) + " over all polylines, geodesics and contours");
    }
  }

  void gaussian(const json::Value& g, int index) {
    check_members(g, {"name", "mean", "covariance", "product_of", "parallel_transport", "visible",
                      "color", "width", "contours", "on_sphere", "tangent_plane", "marker",
                      "label"});
    const std::string name = g["name"].string();
    if (out_.gaussians.contains(name)) fail(g["name"], "a Gaussian named '" + name + "' exists");
    std::optional<Gaussian<Sphere2>> made;
    if (const auto* p = g.find("product_of")) {
      if (g.contains("mean") || g.contains("covariance")) {
        fail(g, "give either product_of or mean and covariance, not both");
      }
      std::vector<Gaussian<Sphere2>> factors;
      for (const json::Value& n : read_array(*p, kMaxGaussians)) factors.push_back(named(n));
      if (factors.empty()) fail(*p, "expected the names of at least one Gaussian");
      ProductOptions<Sphere2> options;
      options.parallel_transport = g.bool_or("parallel_transport", true);
      made = with_path(*p, [&] { return riemlab::product(factors, options).gaussian; });
    } else {
      const Eigen::Vector3d mean = read_unit_vector(g["mean"]);
      const Eigen::Matrix2d cov = scene_covariance(g["covariance"], 2, "Gaussian on S2");
      made = with_path(g["covariance"], [&] { return Gaussian<Sphere2>(mean, cov); });
    }
    out_.gaussians.emplace(name, *made);
    if (!g.bool_or("visible", true)) return;
    draw_gaussian(g, *made, index);
  }

  void draw_gaussian(const json::Value& g, const Gaussian<Sphere2>& gaussian, int index) {
    const render::Color color = g.contains("color")
                                    ? read_color(g["color"])
                                    : kPalette[static_cast<std::size_t>(index) % kPalette.size()];
    const float width = static_cast<float>(
        g.contains("width") ? read_positive_at_most(g["width"], render::kMaxPixelSize) : 2.5);
    std::vector<double> contours = {1.0, 2.0};
    if (const auto* c = g.find("contours")) {
      read_array(*c, kMaxContours);
      contours = c->numbers();
      for (double k : contours) {
        if (!(k > 0.0 && k <= kMaxContourSigma)) {
          fail(*c, "contour levels (standard deviations) must lie in (0, " +
                       format(kMaxContourSigma) + "], got " + format(k));
        }
      }
    }
    const Eigen::Vector3d mu = gaussian.mean();
    // The tangent plane at the mean with the contours on it (paper Fig. 1a, 3).
    bool plane = false;
    double half_size = 0.0;
    float plane_alpha = 0.25f;
    if (const auto* t = g.find("tangent_plane")) {
      if (t->is_bool()) {
        plane = t->as_bool();
      } else {
        check_members(*t, {"half_size", "opacity"});
        plane = true;
        if (const auto* h = t->find("half_size")) {
          half_size = read_positive_at_most(*h, render::kMaxWorldCoordinate);
        }
        if (const auto* o = t->find("opacity")) {
          plane_alpha = static_cast<float>(o->number());
          if (!(plane_alpha >= 0.0f && plane_alpha <= 1.0f)) fail(*o, "must lie in [0, 1]");
        }
      }
    }
    if (plane) {
      const double largest_sd =
          std::sqrt(symmetric_eigen<2>(gaussian.covariance()).values.maxCoeff());
      const double k_max =
          contours.empty() ? 1.0 : *std::max_element(contours.begin(), contours.end());
      if (half_size == 0.0) half_size = std::clamp(1.15 * k_max * largest_sd, 0.15, 1.0);
      // The contours on the plane reach k sigma from the mean, in world units.
      if (!(k_max * largest_sd <= render::kMaxWorldCoordinate)) {
        fail(g, "its contours on the tangent plane reach " + format(k_max * largest_sd) +
                    " from the mean, beyond the " + format(render::kMaxWorldCoordinate) +
                    " world units a scene may span (a smaller covariance, or no tangent_plane)");
      }
      render::TangentPlane p;
      p.center = mu.cast<float>();
      p.basis = Sphere2::tangent_basis(mu).cast<float>();
      p.half_size = static_cast<float>(half_size);
      p.fill = rgba(0.75f, 0.75f, 0.8f, plane_alpha);
      p.border = rgba(0.35f, 0.35f, 0.4f, std::min(1.0f, plane_alpha + 0.4f));
      scene().tangent_planes.push_back(p);
      for (double k : contours) {
        count_line_points(g, kContourSamples);
        render::Polyline line;
        line.points = tangent_contour(gaussian, k, kContourSamples);
        line.closed = true;
        line.color = color;
        line.width = width;
        scene().polylines.push_back(std::move(line));
      }
    }
    if (g.bool_or("on_sphere", true)) {
      for (double k : contours) {
        count_line_points(g, kContourSamples);
        render::Polyline line;
        line.points = sphere_contour(gaussian, k, kContourSamples);
        line.closed = true;
        line.color = color;
        line.width = width;
        line.dashed = plane;  // on the sphere, dashed when the plane shows the solid one
        line.dash_length = 0.04f;
        line.gap_length = 0.03f;
        scene().polylines.push_back(std::move(line));
      }
    }
    if (g.bool_or("marker", true)) {
      render::Marker m;
      m.position = mu.cast<float>();
      m.color = color;
      m.size = std::min(3.5f * width, static_cast<float>(render::kMaxPixelSize));
      scene().markers.push_back(m);
    }
    if (const auto* l = g.find("label")) {
      render::Label label;
      label.text = read_text(*l);
      label.anchor_world = mu.cast<float>();
      label.color = color;
      scene().labels.push_back(label);
    }
  }

  void sphere(const json::Value& s) {
    check_members(s, {"visible", "color", "opacity", "heatmap"});
    render::SphereSurface& out = scene().sphere;
    out.visible = s.bool_or("visible", true);
    if (const auto* c = s.find("color")) out.color = read_color(*c);
    if (const auto* o = s.find("opacity")) {
      const double a = o->number();
      if (!(a >= 0.0 && a <= 1.0)) fail(*o, "must lie in [0, 1]");
      out.color[3] = static_cast<float>(a);
    }
    if (const auto* h = s.find("heatmap")) heatmap(*h);
  }

  void heatmap(const json::Value& h) {
    check_members(h, {"field", "gaussians", "weights", "colormap", "range", "colorbar", "label"});
    SphereFieldModel model;
    model.kind = static_cast<FieldKind>(read_choice(h["field"], {"gaussian", "product", "mixture"}));
    const json::Value& names = h["gaussians"];
    for (const json::Value& n : read_array(names, render::kMaxFieldTerms)) {
      model.gaussians.push_back(named(n));
    }
    if (model.gaussians.empty()) fail(names, "expected the names of at least one Gaussian");
    if (model.gaussians.size() > static_cast<std::size_t>(render::kMaxFieldTerms)) {
      fail(names, "at most " + std::to_string(render::kMaxFieldTerms) + " Gaussians");
    }
    if (model.kind == FieldKind::gaussian && model.gaussians.size() != 1) {
      fail(names, "field \"gaussian\" takes exactly one Gaussian");
    }
    if (model.kind == FieldKind::mixture) {
      const json::Value& w = h["weights"];
      std::vector<double> weights = w.numbers(model.gaussians.size());
      with_path(w, [&] { model.set_weights(std::move(weights)); });
    } else if (h.contains("weights")) {
      fail(h["weights"], "weights belong to a \"mixture\" field only");
    }
    render::Heatmap out;
    out.field = model.to_render();
    if (const auto* c = h.find("colormap")) {
      out.colormap = read_choice(*c, {"paper", "viridis"}) == 1 ? render::Colormap::viridis
                                                                : render::Colormap::paper;
    }
    const json::Value* range = h.find("range");
    if (range == nullptr || range->is_string()) {
      // "auto": over the part of the sphere the file's camera sees; "auto_sphere": everywhere.
      const int mode = range == nullptr ? 0 : read_choice(*range, {"auto", "auto_sphere"});
      const auto [lo, hi] = with_path(h, [&] { return model.range(mode == 0 ? &scene().camera : nullptr); });
      out.low = static_cast<float>(lo);
      out.high = static_cast<float>(hi);
    } else {
      const Eigen::Vector2d r = read_range(*range);
      out.low = static_cast<float>(r[0]);
      out.high = static_cast<float>(r[1]);
    }
    out.colorbar = h.bool_or("colorbar", true);
    if (const auto* l = h.find("label")) out.colorbar_label = read_text(*l);
    scene().sphere.heatmap = std::move(out);
    out_.field = std::move(model);
  }

  void geodesic_arc(const json::Value& g) {
    check_members(g, {"from", "to", "color", "width", "dashed", "samples"});
    const Eigen::Vector3d a = sphere_point(g["from"]);
    const Eigen::Vector3d b = sphere_point(g["to"]);
    const int samples = g.contains("samples")
                            ? read_integer_in(g["samples"], kMinGeodesicSamples, kMaxGeodesicSamples)
                            : 64;
    count_line_points(g, samples);
    render::Polyline line;
    line.points = with_path(g, [&] { return geodesic(a, b, samples); });
    line.color = g.contains("color") ? read_color(g["color"]) : rgba(0.1f, 0.1f, 0.1f);
    line.width = static_cast<float>(
        g.contains("width") ? read_positive_at_most(g["width"], render::kMaxPixelSize) : 3.0);
    line.dashed = g.bool_or("dashed", false);
    scene().polylines.push_back(std::move(line));
  }

  void point(const json::Value& p) {
    check_members(p, {"position", "color", "size", "shape", "outline", "label"});
    render::Marker m;
    m.position = any_point(p["position"]).cast<float>();
    if (const auto* c = p.find("color")) m.color = read_color(*c);
    if (const auto* s = p.find("size")) {
      m.size = static_cast<float>(read_positive_at_most(*s, render::kMaxPixelSize));
    }
    if (const auto* s = p.find("shape")) {
      m.shape = static_cast<render::MarkerShape>(
          read_choice(*s, {"disc", "square", "diamond", "cross", "ring"}));
    }
    if (const auto* o = p.find("outline")) m.outline = read_color(*o);
    scene().markers.push_back(m);
    if (const auto* l = p.find("label")) {
      render::Label label;
      label.text = read_text(*l);
      label.anchor_world = m.position;
      label.color = m.color;
      label.color[3] = 1.0f;
      scene().labels.push_back(label);
    }
  }

  void polyline(const json::Value& p) {
    check_members(p, {"points", "color", "width", "width_unit", "dashed", "dash", "closed",
                      "geodesic"});
    render::Polyline line;
    const json::Value& pts = p["points"];
    std::vector<Eigen::Vector3d> points;
    const bool on_sphere = p.bool_or("geodesic", false);
    line.closed = p.bool_or("closed", false);
    // Each arc between geodesic points is drawn with kArcSamples points.
    const long long per_point = on_sphere ? kArcSamples - 1 : 1;
    count_line_points(pts, static_cast<long long>(pts.as_array().size()) * per_point);
    for (const json::Value& x : pts.as_array()) {
      points.push_back(on_sphere ? read_unit_vector(x) : read_position(x));
    }
    if (points.size() < 2) fail(pts, "expected at least two points");
    if (on_sphere) {
      // Consecutive points joined by geodesic arcs.
      const std::size_t n = points.size();
      const std::size_t arcs = line.closed ? n : n - 1;
      for (std::size_t i = 0; i < arcs; ++i) {
        auto arc = with_path(pts, [&] { return geodesic(points[i], points[(i + 1) % n], kArcSamples); });
        if (!line.points.empty()) arc.erase(arc.begin());
        line.points.insert(line.points.end(), arc.begin(), arc.end());
      }
      if (line.closed) line.points.pop_back();
    } else {
      for (const auto& x : points) line.points.push_back(x.cast<float>());
    }
    if (const auto* c = p.find("color")) line.color = read_color(*c);
    if (const auto* u = p.find("width_unit")) {
      line.width_unit = read_choice(*u, {"pixels", "world"}) == 1 ? render::WidthUnit::world
                                                                  : render::WidthUnit::pixels;
    }
    if (const auto* w = p.find("width")) {
      line.width = static_cast<float>(read_positive_at_most(
          *w, line.width_unit == render::WidthUnit::pixels ? render::kMaxPixelSize
                                                           : render::kMaxWorldCoordinate));
    }
    line.dashed = p.bool_or("dashed", false);
    if (const auto* d = p.find("dash")) {
      const Eigen::Vector2d dg = read_vec2(*d);
      const auto ok = [](double x) { return x >= kMinDashLength && x <= render::kMaxWorldCoordinate; };
      if (!ok(dg[0]) || !ok(dg[1])) {
        fail(*d, "expected [dash, gap], both in [" + format(kMinDashLength) + ", " +
                     format(render::kMaxWorldCoordinate) + "] (world arc length), got [" +
                     format(dg[0]) + ", " + format(dg[1]) + "]");
      }
      line.dash_length = static_cast<float>(dg[0]);
      line.gap_length = static_cast<float>(dg[1]);
    }
    scene().polylines.push_back(std::move(line));
  }

  void frame(const json::Value& f) {
    check_members(f, {"origin", "rotation", "quaternion", "length", "width"});
    render::Frame out;
    out.origin = read_position(f["origin"]).cast<float>();
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    if (f.contains("rotation") && f.contains("quaternion")) {
      fail(f, "give either rotation or quaternion, not both");
    }
    if (const auto* m = f.find("rotation")) {
      r = read_square<3>(*m);
      if (!((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6 && r.determinant() > 0)) {
        fail(*m, "expected a rotation matrix (orthonormal, determinant 1)");
      }
    }
    if (const auto* q = f.find("quaternion")) {
      const auto w = q->numbers(4);  // (w, x, y, z), w first (docs/conventions.md)
      const Eigen::Quaterniond quat(w[0], w[1], w[2], w[3]);
      if (!(std::abs(quat.norm() - 1.0) < 1e-6)) fail(*q, "expected a unit quaternion [w, x, y, z]");
      r = quat.normalized().toRotationMatrix();
    }
    const double length =
        f.contains("length") ? read_positive_at_most(f["length"], render::kMaxWorldCoordinate) : 0.3;
    out.axes = (r * length).cast<float>();
    if (const auto* w = f.find("width")) {
      out.width = static_cast<float>(read_positive_at_most(*w, render::kMaxPixelSize));
    }
    scene().frames.push_back(out);
  }

  void ellipsoid(const json::Value& e) {
    check_members(e, {"center", "covariance", "sigma", "color"});
    render::Ellipsoid out;
    out.center = read_position(e["center"]).cast<float>();
    const Eigen::Matrix3d checked = scene_covariance(e["covariance"], 3, "ellipsoid");
    const double sigma =
        e.contains("sigma") ? read_positive_at_most(e["sigma"], kMaxContourSigma) : 1.0;
    const double extent =
        sigma * std::sqrt(symmetric_eigen<3>(checked).values.maxCoeff());
    if (!(extent <= render::kMaxWorldCoordinate)) {
      fail(e["covariance"], "the ellipsoid reaches " + format(extent) + " from its centre, beyond the " +
                                format(render::kMaxWorldCoordinate) + " world units a scene may span");
    }
    const Eigen::Matrix3d l = Eigen::LLT<Eigen::Matrix3d>(checked).matrixL();
    out.transform = (sigma * l).cast<float>();  // unit sphere -> {x : x^T Sigma^-1 x = sigma^2}
    if (const auto* c = e.find("color")) out.color = read_color(*c);
    scene().ellipsoids.push_back(out);
  }

  void label(const json::Value& l) {
    check_members(l, {"text", "at", "pixel", "color", "size", "offset"});
    render::Label out;
    out.text = read_text(l["text"]);
    if (l.contains("at") == l.contains("pixel")) fail(l, "give exactly one of at and pixel");
    if (const auto* a = l.find("at")) out.anchor_world = any_point(*a).cast<float>();
    if (const auto* p = l.find("pixel")) out.pixel = read_pixel(*p).cast<float>();
    if (const auto* c = l.find("color")) out.color = read_color(*c);
    if (const auto* s = l.find("size")) {
      out.size = static_cast<float>(read_positive_at_most(*s, render::kMaxFontSize));
    }
    if (const auto* o = l.find("offset")) out.offset = read_pixel(*o).cast<float>();
    scene().labels.push_back(out);
  }

  static constexpr int kContourSamples = 96;  // points of one contour
  static constexpr int kArcSamples = 24;      // points of one arc of a geodesic polyline

  SceneFile out_;
  int gaussian_index_ = 0;
  long long line_points_ = 0;
};

}  // namespace

SceneFile build_scene(const json::Value& document) { return Builder().build(document); }

// Errors placed in the file by json::located: "<source>:<line>: <path>: ..." where the line is
// known, a parse error's or a file error's message as it is.
SceneFile parse_scene(std::string_view text, const std::string& source_name) {
  try {
    return build_scene(json::parse(text, source_name));
  } catch (const std::exception& e) {
    throw SceneFileError(json::located(source_name, e));
  }
}

SceneFile load_scene_file(const std::string& path) {
  std::string text;
  try {
    text = json::read_text_file(path);
  } catch (const std::exception& e) {
    throw SceneFileError(json::located(path, e));
  }
  return parse_scene(text, path);
}

}  // namespace riemlab::scenes
