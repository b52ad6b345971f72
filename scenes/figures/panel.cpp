#include "scenes/figures/panel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/sphere_drawing.hpp"

namespace riemlab::figures {

render::Camera frame_points(const std::vector<Eigen::Vector3d>& points) {
  render::Camera camera;
  camera.distance = 4.3;
  camera.fov_deg = 38.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p.normalized();
  if (sum.norm() < 1e-9) return camera;
  const Eigen::Vector3d d = sum.normalized();
  camera.azimuth_deg = std::atan2(d.y(), d.x()) * 180.0 / std::numbers::pi;
  camera.elevation_deg = std::asin(std::clamp(d.z(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  return camera;
}

FigureHeader read_header(const json::Value& config) {
  FigureHeader header;
  header.name = config["figure"].string();
  if (const json::Value* c = config.find("camera")) {
    header.camera = read_camera(*c);
  } else if (const json::Value* cs = config.find("cameras")) {
    for (const json::Value& c : cs->as_array()) header.cameras.push_back(read_camera(c));
  }
  return header;
}

std::string parameter_path(const std::string& name, std::optional<std::size_t> index) {
  std::string out = "parameters." + name;
  if (index) out += "[" + std::to_string(*index) + "]";
  return out;
}

render::Scene make_panel(const FigureHeader& header, const std::string& title,
                         const std::vector<Eigen::Vector3d>& focus, int panel) {
  render::Scene scene;
  scene.background = palette::white;
  const auto k = static_cast<std::size_t>(panel);
  if (header.camera)
    scene.camera = *header.camera;
  else if (!header.cameras.empty() && k >= header.cameras.size())
    throw json::TypeError("cameras: the figure has a panel " + std::to_string(k + 1) + " but " +
                          std::to_string(header.cameras.size()) + " cameras");
  else if (!header.cameras.empty())
    scene.camera = header.cameras[k];
  else if (!focus.empty())
    scene.camera = frame_points(focus);
  if (!title.empty()) style::add_title(scene, title);
  return scene;
}

std::string figure_title(const FigureHeader& header, const std::string& text) {
  return style::title_text(header.name, text);
}

void record_convergence(Figure& figure, const std::string& operation, const std::string& what,
                        const std::vector<ConvergenceReport>& reports, const std::string& note) {
  ConvergenceRecord r;
  r.operation = operation;
  r.what = what;
  r.note = note;
  for (const ConvergenceReport& report : reports) {
    r.iterations.push_back(report.iterations);
    r.converged += report.converged;
    // The first step below the looser tolerance (steps[i] is |Delta| of iteration i + 1).
    int loose = report.iterations;
    for (std::size_t i = 0; i < report.steps.size(); ++i)
      if (report.steps[i] < kLooseTolerance) {
        loose = static_cast<int>(i) + 1;
        break;
      }
    r.iterations_to_loose.push_back(loose);
  }
  figure.convergence.push_back(std::move(r));
}

json::Value numbers_header(const FigureHeader& header, const std::string& caption) {
  json::Value out;
  out.set("figure", header.name);
  out.set("caption", caption);
  return out;
}

Figure make_figure(const FigureHeader& header, std::vector<render::Scene> panels,
                   const std::string& caption) {
  Figure fig;
  fig.name = header.name;
  fig.panels = std::move(panels);
  fig.numbers = numbers_header(header, caption);
  return fig;
}

Figure make_figure(const FigureHeader& header, render::Scene panel, const std::string& caption) {
  std::vector<render::Scene> panels;
  panels.push_back(std::move(panel));
  return make_figure(header, std::move(panels), caption);
}

}  // namespace riemlab::figures
