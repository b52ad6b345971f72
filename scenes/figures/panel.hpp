// What every figure's panels and numbers start from. Figures are designed for an image 1024
// pixels high: sizes in pixels (line widths, markers, fonts) are scaled to the actual height when
// drawn (see figure_renderer.hpp).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "scenes/figures/figure_parameters.hpp"
#include "engine/typed/gaussian.hpp"
#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::figures {

inline constexpr float kDesignHeight = 1024.0f;

// A white scene with the figure's camera and `title` (written as given, if not empty, in the
// style's title: figure_style.hpp) in the top-left corner. The camera is the header's camera, or
// its cameras[panel] for a figure with one camera per panel; without either, the panel looks at
// the sphere from the direction of the mean of `focus` (the points the figure is about): see
// frame_points.
render::Scene make_panel(const FigureHeader& header, const std::string& title,
                         const std::vector<Eigen::Vector3d>& focus = {}, int panel = 0);

// Every figure's title has one style: "Fig. 3a: " and the text (header.name is "fig3a").
std::string figure_title(const FigureHeader& header, const std::string& text);

// An orbit camera looking at the sphere's centre from the direction of the mean of `points`
// (unit vectors), far enough for the whole sphere to show.
render::Camera frame_points(const std::vector<Eigen::Vector3d>& points);

// {"figure": name, "caption": ...} (build_figure adds "configuration", the parameters as read).
json::Value numbers_header(const FigureHeader& header, const std::string& caption);

// A figure named header.name, drawn as `panels` (left to right), whose numbers start with
// numbers_header(header, caption); the builder adds what its picture shows.
Figure make_figure(const FigureHeader& header, std::vector<render::Scene> panels,
                   const std::string& caption);
Figure make_figure(const FigureHeader& header, render::Scene panel, const std::string& caption);

// The looser tolerance the convergence table also counts iterations to (the engine's is 1e-10).
inline constexpr double kLooseTolerance = 1e-6;

// Records the convergence of `reports` (one per run of `operation`) in the figure, for the
// convergence table of `riemlab figures` (convergence.hpp). `note` says where and why the
// iterations differ from the paper's "typically 2-5".
void record_convergence(Figure& figure, const std::string& operation, const std::string& what,
                        const std::vector<ConvergenceReport>& reports, const std::string& note = "");

}  // namespace riemlab::figures
