// What the explorer shows and edits: one scene model per kind of scene (the paper's figures, or a
// plain scene file). A model keeps its parameters (the scene file's configuration), rebuilds its
// render::Scene from them through the same builder the figures use, and lists what the mouse
// can grab. The explorer (explorer.hpp) owns the camera, the display settings and the input.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/gui/sphere_picking.hpp"
#include "app/gui/teaching.hpp"
#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::gui {

// A switch the model understands, shown as a checkbox and settable by a replayed `toggle` event.
struct Toggle {
  std::string name;   // e.g. "parallel_transport"
  std::string label;  // e.g. "parallel transport"
  bool value = false;
};

class SceneModel {
 public:
  virtual ~SceneModel() = default;

  // A short title, e.g. "Product of Gaussians (Fig. 3)".
  virtual std::string title() const = 0;
  // The scene for the current parameters. Throws riemlab::Error (or json::TypeError) if the
  // parameters cannot be built; the explorer then restores the last parameters that could.
  virtual render::Scene build() = 0;

  // Points the mouse can drag along the sphere, and what dragging one does.
  virtual std::vector<Handle> handles() const { return {}; }
  virtual void drag_handle(const std::string& id, const Eigen::Vector3d& to) {
    (void)id;
    (void)to;
  }

  // Named switches (parallel transport, data shown, ...).
  virtual std::vector<Toggle> toggles() const { return {}; }
  // Sets (or flips, without a value) a switch; false if the model has no switch of that name.
  virtual bool set_toggle(std::string_view name, std::optional<bool> value) {
    (void)name;
    (void)value;
    return false;
  }

  // ImGui widgets editing the parameters (means, covariances, choices); true if any changed.
  virtual bool edit_parameters() { return false; }
  // The live numbers: means, covariances, iterations, final |Delta|, converged (for the panel and
  // for --state). Valid after build().
  virtual json::Value numbers() const { return json::Value::Object{}; }

  // Sets the value at a path of the scene file ("parameters.gaussians[0].covariance") from a
  // replayed `edit` event; a covariance may also be given as {"sigma1", "sigma2", "angle"}.
  // Returns a note for the user (e.g. a clamped value), or throws json::TypeError for an unknown
  // path. The explorer rebuilds afterwards, and undoes the edit if the scene cannot be built.
  virtual std::string edit(const std::string& path, const json::Value& value) {
    (void)value;
    throw json::TypeError("this scene has no parameter '" + path + "' to edit");
  }

  // The scene as drawn in a view of this size: figures scale their pixel sizes (designed for
  // 1024 pixels high) and widen the field of view of a view narrower than it is high.
  virtual render::Scene for_view(render::Scene scene, const render::Viewport& view) const {
    (void)view;
    return scene;
  }

  // The scene file as edited, in the format it was read from.
  virtual json::Value to_json() const = 0;
  // What Save writes (the panel's button, Ctrl+S, a `save` command, --save-scene): to_json() as
  // a file; the data mode writes its model file. Throws naming the file and the reason.
  virtual void save(const std::string& path) const;
  // The name the Save field starts with, and whether the Scene section offers scene files to open.
  virtual std::string default_save_name() const { return "scene.json"; }
  virtual bool opens_scene_files() const { return true; }
  // Which of the model's views build() draws (the data mode's panel): when it changes, the
  // explorer starts from that view's own camera instead of keeping the one orbited so far.
  virtual int view() const { return 0; }

  // Work between frames (the data mode's refit on a thread of its own): poll() is called every
  // frame and says whether the model changed, so that the explorer rebuilds; busy() while the
  // work runs (the window then keeps drawing, to show its progress); wait() blocks until it is
  // done (before the last frame of a --frames run, so that its files hold the outcome).
  virtual bool poll() { return false; }
  virtual bool busy() const { return false; }
  virtual void wait() {}

  // Gauss-Newton stepping for the teaching mode, if the scene has an iteration to show.
  virtual TeachingStepper* teaching() { return nullptr; }
  const TeachingStepper* teaching() const { return const_cast<SceneModel*>(this)->teaching(); }

  // Copies, for undoing an edit that cannot be built.
  virtual std::unique_ptr<SceneModel> clone() const = 0;
};

}  // namespace riemlab::gui
