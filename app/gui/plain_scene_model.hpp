// A plain scene file (docs/scene-format.md, not a figure) shown as it is: the renderer's own
// scene-file builder (scenes/) makes the scene; nothing is draggable.
#pragma once

#include "app/gui/scene_model.hpp"

namespace riemlab::gui {

class PlainSceneModel final : public SceneModel {
 public:
  PlainSceneModel(json::Value document, std::string source);

  std::string title() const override { return "scene file " + source_; }
  render::Scene build() override;
  json::Value to_json() const override { return document_; }
  std::unique_ptr<SceneModel> clone() const override {
    return std::make_unique<PlainSceneModel>(*this);
  }

 private:
  json::Value document_;
  std::string source_;
};

}  // namespace riemlab::gui
