#include "app/gui/plain_scene_model.hpp"

#include "scenes/scene_file.hpp"

namespace riemlab::gui {

PlainSceneModel::PlainSceneModel(json::Value document, std::string source)
    : document_(std::move(document)), source_(std::move(source)) {}

render::Scene PlainSceneModel::build() { return scenes::build_scene(document_).scene; }

}  // namespace riemlab::gui
