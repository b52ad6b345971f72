// Figure configurations are read as strictly as scene files (issue 11): a key the builder never
// reads is an error naming it and the keys allowed at its place, a misspelt required key is named
// beside the missing one, arrays are bounded before any work, matrices and covariances are read
// safely, and a built figure must be drawable (scenes/figures/figure_config.cpp, config_reader.cpp).
#include <catch2/catch.hpp>

#include <string>

#include "scenes/figures/config_reader.hpp"
#include "scenes/json_fields.hpp"
#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figures.hpp"
#include "engine/errors.hpp"

using namespace riemlab;
using Catch::Matchers::Contains;

namespace {

json::Value config_of(std::string_view name) {
  return figures::load_figure_config(figures::default_figure_dir(), name);
}

// The error of building `config` as figure `name` ("" if it builds).
std::string build_error(std::string_view name, const json::Value& config) {
  try {
    figures::build_figure(*figures::find_figure(name), config, std::string(name) + ".json");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("the shipped figure configurations use every key they have", "[figures][config]") {
  for (const char* name : {"fig1a", "fig1b", "fig2a", "fig2b", "fig3a", "fig4a", "fig9"}) {
    INFO(name);
    CHECK(build_error(name, config_of(name)).empty());
  }
}

TEST_CASE("an unknown key is an error naming it and the keys allowed there", "[figures][config]") {
  SECTION("in the parameters") {
    json::Value c = config_of("fig1b");
    c["parameters"].set("p_h", json::Value::Array{1.0, 0.0, 0.0});
    const std::string e = build_error("fig1b", c);
    CHECK_THAT(e, Contains("fig1b.json") && Contains("parameters: unknown key 'p_h'") &&
                      Contains("allowed here: g, h, p_g"));
  }
  SECTION("in an element of a list") {
    json::Value c = config_of("fig3a");
    c["parameters"]["gaussians"].at(1).set("weight", 2.0);
    CHECK_THAT(build_error("fig3a", c),
               Contains("parameters.gaussians[1]: unknown key 'weight'; allowed here: covariance, mean"));
  }
  SECTION("at the top level") {
    json::Value c = config_of("fig1a");
    c.set("camrea", json::Value::Object{});
    CHECK_THAT(build_error("fig1a", c),
               Contains("unknown key 'camrea' at the top level") && Contains("kind, figure, description") &&
                   Contains("camera") && Contains("parameters"));
  }
  SECTION("every unknown key is listed, one per line") {
    json::Value c = config_of("fig1b");
    c["parameters"].set("x", 1.0);
    c["parameters"].set("y", 1.0);
    const std::string e = build_error("fig1b", c);
    CHECK_THAT(e, Contains("unknown key 'x'") && Contains("\n") && Contains("unknown key 'y'"));
  }
}

TEST_CASE("a misspelt required key is named beside the missing one", "[figures][config]") {
  json::Value c = config_of("fig3a");
  json::Value::Object& g = c["parameters"]["gaussians"].at(0).as_object();
  for (auto& [key, value] : g)
    if (key == "covariance") key = "covarinace";
  const std::string e = build_error("fig3a", c);
  CHECK_THAT(e, Contains("missing key 'covariance'") &&
                    Contains("parameters.gaussians[0]: unknown key 'covarinace': a misspelling of 'covariance'?"));
}

TEST_CASE("a figure's lists are bounded before any work", "[figures][config]") {
  json::Value c = config_of("fig2a");
  json::Value points = json::Value::Array{};
  for (int i = 0; i <= 1000; ++i) points.push_back(json::Value::Array{0.0, 0.6, 0.8});
  c["parameters"].set("points", points);
  CHECK_THAT(build_error("fig2a", c),
             Contains("parameters.points: 1001 elements, at most 1000 in a figure's parameters"));
}

TEST_CASE("matrices and covariances of figure parameters are read safely", "[figures][config]") {
  SECTION("a matrix of no rows (issue 11, crash 1)") {
    const json::Value v = json::parse(R"({"c": []})", "f.json");
    CHECK_THROWS_WITH(scenes::read_matrix(v["c"], 2, 2),
                      Contains("c: expected a 2 x 2 matrix (rows of numbers), got no rows"));
    CHECK_THROWS_WITH(scenes::read_covariance(v["c"], 3), Contains("got no rows"));
  }
  SECTION("a matrix of empty rows") {
    const json::Value v = json::parse(R"({"c": [[], []]})", "f.json");
    CHECK_THROWS_WITH(scenes::read_matrix(v["c"], 2, 2), Contains("got 2 x 0"));
  }
  SECTION("variances float cannot draw") {
    const json::Value v = json::parse(R"({"tiny": [[1e-300, 0], [0, 1e-300]], "huge": [[1e40, 0], [0, 1]]})");
    CHECK_THROWS_AS(scenes::read_covariance(v["tiny"], 2), CovarianceError);
    CHECK_THROWS_WITH(scenes::read_covariance(v["tiny"], 2),
                      Contains("tiny: covariance") && Contains("outside [1e-20, 1e+30]"));
    CHECK_THROWS_WITH(scenes::read_covariance(v["huge"], 2), Contains("outside [1e-20, 1e+30]"));
  }
}
