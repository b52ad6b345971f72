// What the panels of a show figure draw, prepared once from a ShowInput (show_figure.cpp): the
// models with their colours (a GMM's components, or each frame's GMM of a TP-GMM, moved to a new
// situation by eqs. (26)-(27) or in its own coordinates), the demonstrations (thinned for
// drawing), the reproduction and the explorer's conditioned point as points of the whole
// manifold, and the names of every coordinate. The panel builders (chart_panel.cpp,
// sphere_panel.cpp, orientation_panel.cpp) only draw this.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/show/show_layout.hpp"
#include "engine/io/json.hpp"
#include "engine/learn/reproduce.hpp"
#include "engine/mixture/task_parameters.hpp"
#include "render/scene.hpp"

namespace riemlab::show {

// One colour, one meaning, in every panel (docs/figures.md, "Style").
namespace colours {
extern const render::Color data;          // the demonstrations: gray
extern const render::Color component;     // a GMM's components: purple
extern const render::Color reproduction;  // the reproduction: orange
extern const render::Color band;          // its ±2 σ band in the charts: light orange
extern const render::Color conditioned;   // the explorer's GMR at one input: black
// A TP-GMM's frame j (its GMM, its origin): purple, teal, brown, ... (never the axes' red,
// green and blue, nor the reproduction's orange).
render::Color frame(std::size_t j);
std::string frame_name(std::size_t j);  // "purple", "teal", ...
}  // namespace colours

// At most this many demonstrations and samples are drawn (the rest is in the numbers).
inline constexpr std::size_t kMaxDrawnDemonstrations = 100;
inline constexpr long long kMaxDrawnSamples = 20'000;

// A reproduction's steps as points of the whole manifold: the inputs and the output means in
// place, with the output's covariances.
struct Track {
  Track(const learn::Reproduction& r, int axis);
  learn::Reproduction source;
  Eigen::MatrixXd joint;             // ambient_dim x steps
  std::vector<double> axis_values;   // the axis factor at each step, or the step's index
  int steps() const { return static_cast<int>(joint.cols()); }
  bool is_output(int factor) const;
  Eigen::VectorXd point(int factor, int step) const;       // the factor's coordinates
  Eigen::MatrixXd covariance(int factor, int step) const;  // its tangent block (an output)
};

struct DrawnModel {
  Gmm<Manifold> gmm;
  render::Color colour;
  std::string name;  // "" for a GMM, "frame 1", ... for a TP-GMM's
};

struct DrawnDemo {
  Eigen::MatrixXd points;           // thinned samples, ambient_dim x n
  std::vector<double> axis_values;  // the axis factor of each, or its sample index
  render::Color colour;
};

struct DrawnFrame {
  Eigen::VectorXd b;
  Eigen::MatrixXd a;
  render::Color colour;
  std::string name;
};

struct Drawn {
  Manifold m;
  Layout layout;
  std::vector<std::string> columns;  // every coordinate's name (the data's header, or defaults)
  std::string axis_name;             // the axis factor's column, or "sample"
  std::vector<DrawnModel> models;
  std::vector<DrawnDemo> demos;
  std::size_t demonstrations = 0;    // in the data (some may not be drawn)
  long long data_samples = 0;        // in the data
  std::optional<Track> reproduction;
  std::string reproduction_source;
  std::vector<DrawnFrame> frames;    // a TP-GMM's new situation
  std::optional<Track> conditioned;
  bool local_view = false;           // a TP-GMM drawn in its frames' own coordinates
  bool data_hidden = false;          // data given but not drawable (a TP-GMM's local view without frames)
  int marks = 12;                    // tube ellipses and frames drawn along a reproduction

  // "x, y, z": the factor's coordinate names.
  std::string coordinates(int factor) const;
  // "factor 1: ℝ³ (x, y, z)".
  std::string heading(int factor) const;
  // The components drawn: "the K = 5 components" or "the frames' GMMs (K = 4, 4)".
  std::string models_phrase() const;
};

// A panel as built: its scene, and the numbers it shows (for FIG.json and the tests).
struct BuiltPanel {
  render::Scene scene;
  json::Value numbers;
};

BuiltPanel chart_panel(const Drawn& d, const PanelPlan& plan);        // R^n against the axis
BuiltPanel sphere_panel(const Drawn& d, const PanelPlan& plan);       // S^2
BuiltPanel orientation_panel(const Drawn& d, const PanelPlan& plan);  // S^3, as Fig. 8a

// Shared by the panels: the mean and covariance of factor `factor` of a component (its
// marginal); the steps at which a tube's or a strip's marks are drawn (at most `most`, evenly,
// the first and the last included).
Gaussian<Manifold> factor_marginal(const Gaussian<Manifold>& g, int factor);
std::vector<int> marked_steps(int steps, int most);

}  // namespace riemlab::show
