// The figure scene model, without a window: what a figure declares to drag, what dragging and
// editing write back into its scene file, the views (true / approximate / difference),
// and the conditioning scene's transport switch.
#include <catch2/catch.hpp>

#include <cmath>

#include "scenes/figures/figures.hpp"
#include "app/gui/display_settings.hpp"
#include "app/gui/figure_model.hpp"
#include "engine/typed/product.hpp"
#include "engine/linalg/symmetric_eigen.hpp"
#include "tests/gui/conditioned_curve.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using namespace riemlab::gui;

namespace {

FigureModel open_figure(const std::string& name) {
  const json::Value config = json::parse_file(test::source_path("assets/figures/" + name + ".json"));
  const figures::FigureEntry* entry = figures::find_figure(name);
  REQUIRE(entry != nullptr);
  return FigureModel(config, *entry);
}

const Handle& handle(const std::vector<Handle>& hs, const std::string& id) {
  for (const Handle& h : hs) {
    if (h.id == id) return h;
  }
  FAIL("no handle " << id);
  throw;
}

}  // namespace

TEST_CASE("the product figure's Gaussians can be dragged and their ellipses edited", "[gui][model]") {
  FigureModel model = open_figure("fig3a");
  model.build();
  const std::vector<Handle> hs = model.handles();
  REQUIRE(hs.size() == 6);  // two means, and two axis ends per ellipse
  const Handle& mean = handle(hs, "parameters.gaussians[0].mean");
  CHECK(mean.position.norm() == Approx(1.0));
  CHECK_FALSE(mean.plane_at.has_value());
  const Handle& axis = handle(hs, "parameters.gaussians[0].covariance#axis1");
  REQUIRE(axis.plane_at.has_value());
  CHECK(axis.position.dot(mean.position) == Approx(1.0));  // on the tangent plane at the mean

  // Dragging the mean writes the new point into the scene file, and the figure follows it.
  const Eigen::Vector3d target = Eigen::Vector3d(-0.2, 0.3, 0.93).normalized();
  model.drag_handle(mean.id, target);
  const json::Value saved = model.to_json();
  const Eigen::Vector3d written = test::vec<3>(saved["parameters"]["gaussians"].at(0)["mean"]);
  CHECK((written - target).norm() < 1e-5);
  model.build();
  const Eigen::Vector3d shown = test::vec<3>(model.numbers()["gaussians"].at(0)["mean"]);
  CHECK((shown - target).norm() < 1e-5);

  // Dragging an axis end sets that standard deviation and the angle.
  const Eigen::Vector3d mu = shown;
  const S2::Basis basis = S2::tangent_basis(mu);
  model.drag_handle("parameters.gaussians[0].covariance#axis1", mu + basis * Eigen::Vector2d(0.0, 0.4));
  const Eigen::Matrix2d c = test::mat<2>(model.to_json()["parameters"]["gaussians"].at(0)["covariance"]);
  const EllipseParameters e = ellipse_of(c);
  CHECK(e.sigma1 == Approx(0.4).margin(1e-5));
  CHECK(std::abs(e.angle_deg) == Approx(90.0).margin(1e-3));
  CHECK_NOTHROW(model.build());
}

TEST_CASE("a covariance edit to zero variance is clamped and says so", "[gui][model]") {
  FigureModel model = open_figure("fig3a");
  model.build();
  const std::string note = model.edit("parameters.gaussians[1].covariance",
                                      json::parse(R"({"sigma1": 0.0, "sigma2": 0.2, "angle": 30})"));
  CHECK_THAT(note, Catch::Contains("clamped"));
  const Eigen::Matrix2d c = test::mat<2>(model.to_json()["parameters"]["gaussians"].at(1)["covariance"]);
  const Eigen::Vector2d eig = symmetric_eigen<2>(c).values;
  CHECK(eig.minCoeff() > 0.0);
  CHECK(std::sqrt(eig.minCoeff()) == Approx(kMinStdDev).epsilon(1e-3));
  CHECK_NOTHROW(model.build());
  // A raw singular matrix is not clamped: the builder rejects it (the explorer then undoes it).
  model.edit("parameters.gaussians[1].covariance", json::parse("[[0, 0], [0, 0.04]]"));
  CHECK_THROWS_WITH(model.build(), Catch::Contains("not positive definite"));
  CHECK_THROWS_WITH(model.edit("parameters.nothing", json::Value(1.0)), Catch::Contains("nothing"));
}

TEST_CASE("true, approximate and difference heatmaps", "[gui][model]") {
  FigureModel model = open_figure("fig3a");
  const render::Scene truth = model.build();
  REQUIRE(model.view_names().size() == 3);
  REQUIRE(model.set_toggle("heatmap=approximate", std::nullopt));
  const render::Scene approx = model.build();
  REQUIRE(model.set_toggle("heatmap=difference", std::nullopt));
  const render::Scene diff = model.build();
  CHECK(model.view() == 2);
  REQUIRE(truth.sphere.heatmap);
  REQUIRE(approx.sphere.heatmap);
  REQUIRE(diff.sphere.heatmap);
  CHECK(diff.sphere.heatmap->low == -diff.sphere.heatmap->high);
  for (const Eigen::Vector3f& x : {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0.6f, 0.0f, 0.8f),
                                  Eigen::Vector3f(-0.36f, 0.48f, 0.8f)}) {
    const float t = field_value(truth.sphere.heatmap->field, x);
    const float a = field_value(approx.sphere.heatmap->field, x);
    CHECK(field_value(diff.sphere.heatmap->field, x) == Approx(t - a).margin(1e-3));
  }
  // At the product's mean the approximation agrees with the truth (fig_product.cpp's shift).
  const Eigen::Vector3f mode = test::vec<3>(model.numbers()["product"]["mean"]).cast<float>();
  CHECK(std::abs(field_value(diff.sphere.heatmap->field, mode)) < 1e-3f);
  CHECK(model.set_toggle("heatmap", std::nullopt));  // cycles back to the truth
  CHECK(model.view() == 0);
  CHECK_FALSE(model.set_toggle("no_such_switch", std::nullopt));
}

TEST_CASE("the product figure steps through its Gauss-Newton iterations", "[gui][model][teaching]") {
  FigureModel model = open_figure("fig3a");
  model.build();
  TeachingStepper* stepper = model.teaching();
  REQUIRE(stepper != nullptr);
  for (int i = 0; i < 10 && !stepper->converged(); ++i) stepper->step();
  const Eigen::Vector3d product_mean = test::vec<3>(model.numbers()["product"]["mean"]);
  CHECK((stepper->estimate() - product_mean).norm() < 1e-9);
}

TEST_CASE("the conditioning figure's transport switch changes the conditioned curve", "[gui][model]") {
  FigureModel model = open_figure("fig9");
  model.build();
  const json::Value with = model.numbers()["explorer_conditioning"];
  CHECK(with["parallel_transport"].as_bool());
  bool listed = false;
  for (const Toggle& t : model.toggles()) listed |= t.name == "parallel_transport" && t.value;
  CHECK(listed);
  REQUIRE(model.set_toggle("parallel_transport", std::nullopt));
  model.build();
  const json::Value without = model.numbers()["explorer_conditioning"];
  CHECK_FALSE(without["parallel_transport"].as_bool());
  REQUIRE(with["curve"].size() == without["curve"].size());
  CHECK(test::largest_mean_gap(with["curve"], without["curve"]) > 1e-3);
  // With transport, the curve matches the figure's own yellow means.
  const json::Value figure_means = model.numbers()["with_transport"]["means"];
  for (std::size_t i = 0; i < figure_means.size(); ++i) {
    CHECK((test::vec<3>(figure_means.at(i)["mean"]) - test::vec<3>(with["curve"].at(i)["mean"])).norm() < 1e-9);
  }
  // Teaching: the conditioning at t, one Gauss-Newton iteration at a time.
  TeachingStepper* stepper = model.teaching();
  REQUIRE(stepper != nullptr);
  CHECK_THAT(stepper->operation(), Catch::Contains("conditioning"));
}

TEST_CASE("the conditioning figure's joint mean on S^2 can be dragged", "[gui][model]") {
  // Fig. 9's mean is a point of R x S^2, {"t": ..., "x": [...]}: its S^2 part is a handle.
  FigureModel model = open_figure("fig9");
  model.build();
  const std::vector<Handle> hs = model.handles();
  REQUIRE(hs.size() == 1);
  const Handle& x = handle(hs, "parameters.joint.mean.x");
  CHECK(x.position.norm() == Approx(1.0));
  const json::Value before = model.numbers()["with_transport"]["means"];

  const Eigen::Vector3d target = Eigen::Vector3d(0.6, 0.3, 0.74).normalized();
  model.drag_handle(x.id, target);
  const Eigen::Vector3d written = test::vec<3>(model.to_json()["parameters"]["joint"]["mean"]["x"]);
  CHECK((written - target).norm() < 1e-5);
  CHECK(model.to_json()["parameters"]["joint"]["mean"]["t"].number() == 0.0);  // t is kept
  model.build();
  // The conditioned means follow: at t = 0 (the input's mean) the conditional mean is x itself,
  // as dragged (the figure is built from the field; the file has it rounded to 1e-6).
  const json::Value after = model.numbers()["with_transport"]["means"];
  REQUIRE(after.size() == before.size());
  bool found_t0 = false;
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (std::abs(after.at(i)["t"].number()) > 1e-9) continue;
    found_t0 = true;
    CHECK((test::vec<3>(after.at(i)["mean"]) - target).norm() < 1e-9);
  }
  CHECK(found_t0);
  CHECK(test::largest_mean_gap(before, after) > 0.1);
}
