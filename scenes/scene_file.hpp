// Scene files (JSON, docs/scene-format.md) -> render::Scene, built with the engine: Gaussians on
// S^2 and their products, covariance contours on tangent planes and mapped onto the sphere by
// Exp, geodesics Exp_g(t Log_g(h)), and the heatmap's field and colour range.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "scenes/json_fields.hpp"
#include "scenes/sphere_field.hpp"
#include "engine/io/json.hpp"
#include "render/camera.hpp"
#include "render/scene.hpp"

namespace riemlab::scenes {

struct SceneFile {
  render::Scene scene;
  render::Viewport size{1024, 1024};  // "size" in the file, or the default
  std::optional<SphereFieldModel> field;  // the heatmap's field as engine objects, if any
  std::map<std::string, Gaussian<Sphere2>> gaussians;  // by name, products included
};

// Builds from a parsed document. Throws SceneFileError "<path>: <problem>" (and json::TypeError
// for values of the wrong type), engine errors for invalid Gaussians (with the member's path).
SceneFile build_scene(const json::Value& document);

// Parses and builds; every error is a SceneFileError whose message starts with `source_name`.
SceneFile parse_scene(std::string_view text, const std::string& source_name);

// Reads, parses and builds a file; errors start with the file's path (a missing file included).
SceneFile load_scene_file(const std::string& path);

}  // namespace riemlab::scenes
