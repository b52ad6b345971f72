// The figures' typed parameters as the explorer sees them (app/gui/figure_parameters.hpp): every
// field a figure declares names the value of its scene file it was read from, a drag changes the
// field and not the file until it is written, and a number goes through the file.
#include <catch2/catch.hpp>

#include <limits>
#include <set>

#include "app/gui/figure_model.hpp"
#include "app/gui/figure_parameters.hpp"
#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/figure_config.hpp"
#include "scenes/json_fields.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using namespace riemlab::gui;

namespace {

json::Value figure_file(std::string_view name) {
  return figures::load_figure_config(figures::default_figure_dir(), name);
}

}  // namespace

TEST_CASE("every field a figure declares names the value it was read from", "[gui][fields]") {
  int points = 0, gaussians = 0, toggles = 0;
  for (const figures::FigureEntry& entry : figures::registry()) {
    INFO(entry.name);
    const json::Value config = figure_file(entry.name);
    const auto parameters = figures::read_figure(entry, config, std::string(entry.name));
    const FigureFields f = fields_of(*parameters);
    std::set<std::string> paths;
    for (const FigureFields::Point& p : f.points) {
      INFO(p.path);
      CHECK(paths.insert(p.path).second);
      const Eigen::Vector3d written = figures::read_sphere_point(value_at(config, parse_json_path(p.path)));
      CHECK((written - *p.x).norm() < 1e-12);
      ++points;
    }
    for (const FigureFields::Gaussian& g : f.gaussians) {
      INFO(g.path);
      CHECK(paths.insert(g.path).second);
      const Eigen::Vector3d mean = figures::read_sphere_point(value_at(config, parse_json_path(g.mean_path())));
      const Eigen::Matrix2d covariance =
          scenes::read_covariance(value_at(config, parse_json_path(g.covariance_path())), 2);
      CHECK((mean - *g.mean).norm() < 1e-12);
      CHECK((covariance - *g.covariance).norm() < 1e-12);
      ++gaussians;
    }
    for (const FigureFields::Toggle& t : f.toggles) {
      INFO(t.path);
      CHECK(paths.insert(t.path).second);
      const json::Value* given = config["parameters"].find(t.key());
      if (given != nullptr) CHECK(given->as_bool() == *t.on);
      ++toggles;
    }
    for (const FigureFields::Scalar& s : f.scalars) {
      INFO(s.path);
      CHECK(paths.insert(s.path).second);
      REQUIRE(s.path.rfind("parameters.", 0) == 0);
      const json::Value* given = config["parameters"].find(s.path.substr(11));
      if (given != nullptr) CHECK(given->as_number() == s.value);
    }
  }
  // (Fig. 1-5 and 9 have points, Fig. 3 and 4 Gaussians, Fig. 6 and 8 switches.)
  CHECK(points >= 15);
  CHECK(gaussians >= 6);
  CHECK(toggles >= 3);
}

TEST_CASE("a drag changes the figure's field, and the file is written at to_json", "[gui][fields]") {
  const json::Value file = figure_file("fig3b");
  FigureModel model(file, *figures::find_figure("fig3b"));
  model.build();
  const Eigen::Vector3d to = Eigen::Vector3d(0.3, -0.4, 0.87).normalized();
  model.drag_handle("parameters.starts[2]", to);
  model.drag_handle("parameters.gaussians[1].mean", Eigen::Vector3d(0.6, 0.05, 0.8));
  model.build();
  const json::Value written = model.to_json();
  CHECK((test::vec<3>(written["parameters"]["starts"].at(2)) - to).norm() < 1e-6);
  // What was not moved is written as the file gave it (not normalised, not rounded).
  CHECK(json::dump(written["parameters"]["starts"].at(1)) == json::dump(file["parameters"]["starts"].at(1)));
  CHECK(json::dump(written["parameters"]["gaussians"].at(0)) == json::dump(file["parameters"]["gaussians"].at(0)));
  CHECK(written["description"].string() == file["description"].string());
  // The file written reproduces the figure shown (up to the 1e-6 rounding of the points).
  const figures::Figure again = figures::build_figure(*figures::find_figure("fig3b"), written, "saved");
  const Eigen::Vector3d shown = test::vec<3>(model.numbers()["product"]["mean"]);
  CHECK((test::vec<3>(again.numbers["product"]["mean"]) - shown).norm() < 1e-5);
  CHECK(test::vec<3>(again.numbers["gaussians"].at(1)["mean"]).isApprox(Eigen::Vector3d(0.6, 0.05, 0.8).normalized(), 1e-5));
}

TEST_CASE("a number is edited through the file and checked as the file is", "[gui][fields]") {
  FigureModel model(figure_file("fig3a"), *figures::find_figure("fig3a"));
  model.build();
  model.drag_handle("parameters.gaussians[0].mean", Eigen::Vector3d(0.1, 0.2, 0.97));
  // max_iterations is a default fig3a.json does not write: the edit adds it.
  CHECK(model.edit("parameters.max_iterations", json::Value(40.0)).empty());
  CHECK_NOTHROW(model.build());
  const json::Value written = model.to_json();
  CHECK(written["parameters"]["max_iterations"].as_number() == 40.0);
  // The drag before the edit is kept.
  CHECK((test::vec<3>(written["parameters"]["gaussians"].at(0)["mean"]) -
         Eigen::Vector3d(0.1, 0.2, 0.97).normalized()).norm() < 1e-6);
  model.edit("parameters.ellipse_sigma", json::Value(10.0));
  CHECK_THROWS_WITH(model.build(), Catch::Contains("parameters.ellipse_sigma") && Catch::Contains("outside [0.1, 3]"));
}

TEST_CASE("a drag to no direction moves nothing", "[gui][fields]") {
  FigureModel model(figure_file("fig3a"), *figures::find_figure("fig3a"));
  model.build();
  const json::Value before = model.numbers()["gaussians"];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  model.drag_handle("parameters.gaussians[0].mean", Eigen::Vector3d::Zero());
  model.drag_handle("parameters.gaussians[0].mean", Eigen::Vector3d(nan, 0.0, 1.0));
  model.drag_handle("parameters.gaussians[0].covariance#axis1", Eigen::Vector3d(0.0, nan, 1.0));
  CHECK_NOTHROW(model.build());
  CHECK(json::dump(model.numbers()["gaussians"]) == json::dump(before));
}
