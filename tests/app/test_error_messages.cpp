// Errors a user reads, in the words they get: a GUI edit that cannot be built names the field
// once, after the figure's name; a figure whose points are antipodal quotes them as the file
// writes them; an events file error names the file and the line; a demonstrations CSV with a
// byte order mark reads, and one with an absurd value names its row and column.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "scenes/figures/figure_config.hpp"
#include "scenes/figures/figures.hpp"
#include "app/gui/figure_model.hpp"
#include "app/gui/input_event.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "tests/support/process.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

std::string message_of(const auto& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

json::Value figure_config(const std::string& name) {
  return json::parse_file(test::source_path("assets/figures/" + name + ".json"));
}

struct TempFile {
  fs::path path;
  TempFile(const std::string& name, const std::string& text)
      : path(fs::temp_directory_path() / (std::to_string(::getpid()) + "_" + name)) {
    std::ofstream(path) << text;
  }
  ~TempFile() { fs::remove(path); }
};

}  // namespace

TEST_CASE("a GUI edit that cannot be built names the figure once and the field", "[app][messages]") {
  const figures::FigureEntry* entry = figures::find_figure("fig3a");
  REQUIRE(entry != nullptr);
  gui::FigureModel model(figure_config("fig3a"), *entry);
  model.build();
  model.edit("parameters.gaussians[0].covariance", json::parse("[[0.1, 0.5], [0.5, 0.1]]", "edit"));
  const std::string message = message_of([&] { model.build(); });
  CHECK_THAT(message, StartsWith("fig3a: parameters.gaussians[0].covariance: "));
  CHECK_THAT(message, Contains("not positive definite"));
  CHECK_THAT(message, !Contains("fig3a: fig3a:"));
  CHECK_THAT(message, !Contains("<root>"));
}

TEST_CASE("figures: antipodal points are quoted as the file writes them", "[app][messages]") {
  const figures::FigureEntry* entry = figures::find_figure("fig3a");
  json::Value config = figure_config("fig3a");
  json::Value& gaussians = config["parameters"]["gaussians"];
  gaussians.at(0)["mean"] = json::Value::Array{0, 0, 2};
  gaussians.at(1)["mean"] = json::Value::Array{0, 0, -3};
  config["parameters"].as_object().erase(
      std::remove_if(config["parameters"].as_object().begin(), config["parameters"].as_object().end(),
                     [](const auto& member) { return member.first == "initial"; }),
      config["parameters"].as_object().end());
  const std::string message = message_of([&] { figures::build_figure(*entry, config, "fig3a.json"); });
  INFO(message);
  CHECK_THAT(message, StartsWith("fig3a.json: "));
  CHECK_THAT(message, Contains("antipode"));
  CHECK_THAT(message, Contains("parameters.gaussians[1].mean = [0,0,-3] is the antipode of "
                               "parameters.gaussians[0].mean = [0,0,2]"));
}

TEST_CASE("an events file error names the file and the line", "[app][messages]") {
  const TempFile events("events.json", "[\n  {\"frame\": 0, \"type\": \"key\", \"key\": \"a\"},\n"
                                       "  {\"frame\": \"one\", \"type\": \"key\", \"key\": \"b\"}\n]\n");
  CHECK(message_of([&] { gui::read_event_file(events.path.string()); }) ==
        events.path.string() + ":3: [1].frame: expected a number, found a string");
  const TempFile broken("broken.json", "[{\"frame\": 0,}]");
  CHECK_THAT(message_of([&] { gui::read_event_file(broken.path.string()); }),
             StartsWith(broken.path.string() + ":1:14: "));
}

TEST_CASE("demonstrations: a byte order mark reads, an absurd value names row and column", "[app][messages]") {
  const std::string csv = test::read_text(test::source_path("assets/bimanual/pouring.csv"));
  const auto demos = bimanual::parse_pouring_csv(csv, "pouring.csv");
  const auto with_bom = bimanual::parse_pouring_csv("\xEF\xBB\xBF" + csv, "bom.csv");
  REQUIRE(with_bom.size() == demos.size());
  CHECK(with_bom.front().poses.front() == demos.front().poses.front());

  // The first data row's xL1 (column 4) made 1e300: finite, but no position in metres.
  const std::string header = "demo,location,t,xL1,xL2,xL3,qLw,qLx,qLy,qLz,xR1,xR2,xR3,qRw,qRx,qRy,qRz\n";
  const std::string row = "0,0,0.0,1e300,0,0,1,0,0,0,0,0,0,1,0,0,0\n";
  CHECK(message_of([&] { bimanual::parse_pouring_csv(header + row, "big.csv"); }) ==
        "big.csv:2: column 4 (xL1): 1e+300 is outside [-1000000, 1000000] (t in s, positions in m)");
  CHECK(message_of([&] { bimanual::parse_pouring_csv(header + "0,0,1e999,0,0,0,1,0,0,0,0,0,0,1,0,0,0\n", "inf.csv"); }) ==
        "inf.csv:2: column 3 (t): '1e999' is not a finite number");
}
