#include "app/figures/figure_config.hpp"

#include <stdexcept>

#include "app/scenes/camera_json.hpp"

namespace riemlab::figures {

std::filesystem::path default_figure_dir() { return RIEMLAB_FIGURE_ASSETS_DIR; }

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
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw json::TypeError(path + ": " + what);
  }
  return config;
}

Figure build_figure(const FigureEntry& entry, const json::Value& config, const std::string& source) {
  try {
    Figure figure = entry.build(config);
    json::Value cameras;
    for (const render::Scene& panel : figure.panels) cameras.push_back(scenes::camera_to_json(panel.camera));
    figure.numbers.set("cameras", std::move(cameras));
    return figure;
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": " + std::string(entry.name) + ": " + e.what());
  }
}

}  // namespace riemlab::figures
