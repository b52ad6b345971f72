// What every figure's panels and numbers start from. Figures are designed for an image 1024
// pixels high: sizes in pixels (line widths, markers, fonts) are scaled to the actual height when
// drawn (see figure_renderer.hpp).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/figures/figure.hpp"
#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::figures {

inline constexpr float kDesignHeight = 1024.0f;

// A white scene with the configuration's camera and a title in the top-left corner. The camera is
// config["camera"], or config["cameras"][panel] for a figure with one camera per panel; without
// either, the panel looks at the sphere from the direction of the mean of `focus` (the points the
// figure is about): see frame_points.
render::Scene make_panel(const json::Value& config, const std::string& title,
                         const std::vector<Eigen::Vector3d>& focus = {}, int panel = 0);

// An orbit camera looking at the sphere's centre from the direction of the mean of `points`
// (unit vectors), far enough for the whole sphere to show.
render::Camera frame_points(const std::vector<Eigen::Vector3d>& points);

// {"figure": name, "caption": ..., "configuration": the parameters it was built from}.
json::Value numbers_header(const json::Value& config, const std::string& caption);

// A figure named config["figure"], drawn as `panels` (left to right), whose numbers start with
// numbers_header(config, caption); the builder adds what its picture shows.
Figure make_figure(const json::Value& config, std::vector<render::Scene> panels,
                   const std::string& caption);
Figure make_figure(const json::Value& config, render::Scene panel, const std::string& caption);

}  // namespace riemlab::figures
