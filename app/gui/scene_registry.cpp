#include "app/gui/scene_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figures.hpp"
#include "app/gui/data_model.hpp"
#include "app/gui/figure_model.hpp"
#include "app/gui/gui_options.hpp"
#include "app/gui/plain_scene_model.hpp"
#include "engine/io/assets.hpp"

namespace riemlab::gui {

using io::assets_dir;  // engine/io/assets.hpp: where riemlab's assets are looked for

std::unique_ptr<SceneModel> open_scene_model(const std::string& path) {
  json::Value config = json::parse_file(path);
  if (!config.is_object()) throw json::TypeError(path + ": a scene file is a JSON object");
  const std::string kind = config.string_or("kind", "");
  if (kind == "figure" || (kind.empty() && config.contains("figure"))) {
    const std::string name = config["figure"].string();
    const figures::FigureEntry* entry = figures::find_figure(name);
    if (entry == nullptr) {
      throw json::TypeError(config["figure"].path() + ": no figure named '" + name +
                            "' (riemlab figures --help lists them)");
    }
    figures::check_figure_config(config, name, path);
    return std::make_unique<FigureModel>(std::move(config), *entry);
  }
  return std::make_unique<PlainSceneModel>(std::move(config), path);
}

std::unique_ptr<SceneModel> open_data_model(const GuiOptions& options) {
  DataSources s;
  s.data = *options.data;
  s.manifold = options.manifold;
  s.model = options.model;
  s.frames = options.task_frames;
  if (options.components) s.components = *options.components;
  return std::make_unique<DataModel>(std::move(s));
}

std::string default_scene_path() { return (assets_dir() / "figures" / "fig3a.json").string(); }

std::vector<std::filesystem::path> known_scene_files() {
  std::vector<std::filesystem::path> files;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(assets_dir() / "figures", error)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace riemlab::gui
