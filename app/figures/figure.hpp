// A figure of the paper, as data: one or more panels (each a render::Scene, drawn side by side
// into one image) and the numbers the picture shows, as JSON, so that a reader can hold the
// picture against the numbers. Each figure is built by one pure function from its configuration
// (a scene file of kind "figure", assets/figures/NAME.json; docs/scene-format.md).
#pragma once

#include <string>
#include <vector>

#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::figures {

struct Figure {
  std::string name;                   // "fig3a"
  std::vector<render::Scene> panels;  // left to right, each gets an equal share of the width
  json::Value numbers;                // what the picture shows (means, covariances, reports, ...)
};

// A figure's configuration: the parsed scene file (already checked to be of kind "figure" for
// this figure's name). Builders read their parameters from config["parameters"] and the camera
// from config["camera"].
using FigureBuilder = Figure (*)(const json::Value& config);

}  // namespace riemlab::figures
