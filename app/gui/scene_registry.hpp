// Which scene model reads a scene file: the paper's figures (assets/figures/*.json) each have
// their own model, any other scene file is shown as it is.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/scene_model.hpp"

namespace riemlab::gui {

// Reads and builds a scene file. Throws (json::ParseError, json::TypeError, riemlab::Error,
// std::runtime_error) with a message naming the file and the problem.
std::unique_ptr<SceneModel> open_scene_model(const std::string& path);

// The data mode's model (data_model.hpp) from the options --data, --manifold, --model, --frames
// and --components. Throws the readers' errors naming the file and the value.
struct GuiOptions;
std::unique_ptr<SceneModel> open_data_model(const GuiOptions& options);

// The scene shown when no --scene is given: the product of Gaussians with its heatmap (Fig. 3).
std::string default_scene_path();

// The scene files offered in the panel's list (the figures' configurations).
std::vector<std::filesystem::path> known_scene_files();

}  // namespace riemlab::gui
