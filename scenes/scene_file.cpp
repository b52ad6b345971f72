// A scene file read into a render::Scene: the entry points (scene_file.hpp) and the document
// itself, its members, their counts against the limits, the image size, and the order in which
// the primitives are read (Gaussians first, so that the others may name them). Each family of
// primitives is read in a file of its own (scene_builder.hpp).
#include "scenes/scene_file.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

#include "scenes/camera_json.hpp"
#include "scenes/chart_json.hpp"
#include "scenes/scene_builder.hpp"
#include "scenes/scene_limits.hpp"

namespace riemlab::scenes {
namespace detail {
namespace {

// Counts first: a file beyond a limit is refused before any work.
void check_counts(const json::Value& doc) {
  const std::pair<const char*, long long> counted[] = {
      {"gaussians", kMaxGaussians},     {"geodesics", render::kMaxPolylines},
      {"points", render::kMaxMarkers},  {"polylines", render::kMaxPolylines},
      {"frames", render::kMaxFrames},   {"ellipsoids", render::kMaxEllipsoids},
      {"labels", render::kMaxLabels},   {"charts", render::kMaxCharts}};
  for (const auto& [name, limit] : counted) {
    if (const auto* v = doc.find(name)) read_array(*v, limit);
  }
}

// "size": [width, height] in pixels.
render::Viewport read_size(const json::Value& v) {
  const auto s = v.numbers(2);
  const auto ok = [](double x) { return x >= 1 && x <= render::kMaxImageSide && std::floor(x) == x; };
  if (!ok(s[0]) || !ok(s[1])) {
    fail(v, "expected [width, height], integers in [1, " + std::to_string(render::kMaxImageSide) + "]");
  }
  if (s[0] * s[1] > static_cast<double>(render::kMaxImagePixels)) {
    fail(v, "an image of " + format(s[0] * s[1]) + " pixels, at most " +
                std::to_string(render::kMaxImagePixels) + " (e.g. 4096x4096)");
  }
  return {static_cast<int>(s[0]), static_cast<int>(s[1])};
}

}  // namespace

SceneFile SceneBuilder::build(const json::Value& doc) {
  check_members(doc, {"description", "size", "camera", "background", "sphere", "gaussians",
                      "geodesics", "points", "polylines", "frames", "ellipsoids", "labels",
                      "charts"});
  check_counts(doc);
  if (const auto* v = doc.find("size")) out_.size = read_size(*v);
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

}  // namespace detail

SceneFile build_scene(const json::Value& document) { return detail::SceneBuilder().build(document); }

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
