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

render::Scene make_panel(const json::Value& config, const std::string& title,
                         const std::vector<Eigen::Vector3d>& focus, int panel) {
  render::Scene scene;
  scene.background = palette::white;
  if (const json::Value* c = config.find("camera"))
    scene.camera = read_camera(*c);
  else if (const json::Value* cs = config.find("cameras"))
    scene.camera = read_camera(cs->at(static_cast<std::size_t>(panel)));
  else if (!focus.empty())
    scene.camera = frame_points(focus);
  if (!title.empty()) style::add_title(scene, title);
  return scene;
}

std::string figure_title(const json::Value& config, const std::string& text) {
  return style::title_text(config, text);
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

json::Value numbers_header(const json::Value& config, const std::string& caption) {
  json::Value out;
  out.set("figure", config["figure"]);
  out.set("caption", caption);
  if (const json::Value* p = config.find("parameters")) out.set("configuration", *p);
  return out;
}

Figure make_figure(const json::Value& config, std::vector<render::Scene> panels,
                   const std::string& caption) {
  Figure fig;
  fig.name = config["figure"].string();
  fig.panels = std::move(panels);
  fig.numbers = numbers_header(config, caption);
  return fig;
}

Figure make_figure(const json::Value& config, render::Scene panel, const std::string& caption) {
  std::vector<render::Scene> panels;
  panels.push_back(std::move(panel));
  return make_figure(config, std::move(panels), caption);
}

}  // namespace riemlab::figures
