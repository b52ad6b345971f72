#include "app/figures/figure_config.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "app/scenes/camera_json.hpp"
#include "engine/io/assets.hpp"

namespace riemlab::figures {

std::filesystem::path default_figure_dir() { return io::assets_dir() / "figures"; }

void check_figure_config(const json::Value& config, std::string_view name,
                         const std::string& source) {
  if (!config.is_object())
    throw json::TypeError(source + ": a scene file is a JSON object");
  const std::string kind = config["kind"].string();
  if (kind != "figure")
    throw json::TypeError(source + ": kind is '" + kind + "', expected 'figure'");
  const std::string figure = config["figure"].string();
  if (figure != name)
    throw json::TypeError(source + ": figure is '" + figure + "', expected '" + std::string(name) + "'");
  if (!config["parameters"].is_object())
    throw json::TypeError(source + ": parameters must be an object");
}

json::Value load_figure_config(const std::filesystem::path& dir, std::string_view name) {
  const std::string path = (dir / (std::string(name) + ".json")).string();
  json::Value config = json::parse_file(path);
  try {
    check_figure_config(config, name, path);
  } catch (const json::TypeError& e) {
    throw json::TypeError(json::located(path, e), e.line);
  }
  return config;
}

namespace {

// Every array of three numbers under `v` (the points of S^2 a configuration gives, as written).
void collect_points(const json::Value& v, std::vector<const json::Value*>& points) {
  if (v.is_array() && v.size() == 3 &&
      std::all_of(v.as_array().begin(), v.as_array().end(), [](const json::Value& x) { return x.is_number(); })) {
    points.push_back(&v);
  } else if (v.is_array()) {
    for (const json::Value& item : v.as_array()) collect_points(item, points);
  } else if (v.is_object()) {
    for (const auto& [key, member] : v.as_object()) collect_points(member, points);
  }
}

Eigen::Vector3d direction(const json::Value& v) {
  const Eigen::Vector3d x(v.at(0).as_number(), v.at(1).as_number(), v.at(2).as_number());
  return x.norm() > 0.0 ? Eigen::Vector3d(x / x.norm()) : x;
}

// The engine names the points of a cut-locus error as it received them, normalised: a user who
// wrote [0, 0, 2] reads (0, 0, 1). This names, as written in the file, the configuration's points
// that are antipodal to each other or to the origin of S^2's tangent bases, the north pole.
std::string antipodal_points_as_written(const json::Value& config) {
  std::vector<const json::Value*> points;
  if (const json::Value* parameters = config.find("parameters")) collect_points(*parameters, points);
  const auto written = [](const json::Value& v) { return v.path() + " = " + json::dump(v, -1); };
  constexpr double kAntipodal = 1e-9;  // 1 + cos(angle): within ~4e-5 rad of the antipode
  std::vector<std::string> pairs;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d a = direction(*points[i]);
    for (std::size_t j = 0; j < i; ++j) {
      if (1.0 + a.dot(direction(*points[j])) < kAntipodal)
        pairs.push_back(written(*points[i]) + " is the antipode of " + written(*points[j]));
    }
    if (1.0 + a.z() < kAntipodal)
      pairs.push_back(written(*points[i]) + " is the south pole, the antipode of the origin");
  }
  std::string note;
  for (const std::string& pair : pairs) note += (note.empty() ? " (as written in the file: " : "; ") + pair;
  return note.empty() ? note : note + ")";
}

}  // namespace

Figure build_figure(const FigureEntry& entry, const json::Value& config, const std::string& source) {
  try {
    Figure figure = entry.build(config);
    json::Value cameras;
    for (const render::Scene& panel : figure.panels) cameras.push_back(scenes::camera_to_json(panel.camera));
    figure.numbers.set("cameras", std::move(cameras));
    return figure;
  } catch (const std::exception& e) {
    const bool cut_locus = std::string_view(e.what()).find("antipode") != std::string_view::npos;
    if (cut_locus)  // add the points as the user wrote them
      throw std::runtime_error(json::located(source, e) + antipodal_points_as_written(config));
    // "<file>:<line>: <path>: <problem>": the GUI passes the figure's name as the source.
    throw std::runtime_error(json::located(source, e));
  }
}

}  // namespace riemlab::figures
