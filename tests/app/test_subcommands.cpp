// Every `riemlab` subcommand run as a user runs it: the binary, with its defaults (small sizes
// where there is an option), in a fresh folder outside the repository. Each must exit 0 and leave
// what it promises: the files, plausible, and its report on stdout. Also: a copy of the program
// moved elsewhere with its assets finds those, not the source tree's.
#include <catch2/catch.hpp>

#include <stb_image.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "engine/io/json.hpp"
#include "tests/support/process.hpp"
#include "tests/support/reference.hpp"

namespace fs = std::filesystem;
using namespace riemlab;
using riemlab::test::ProcessRun;
using riemlab::test::read_text;

namespace {

// A fresh folder, removed at the end.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name)
      : dir(fs::temp_directory_path() / ("riemlab_subcommands_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
};

std::string shell_quoted(const fs::path& p) {
  std::string quoted(1, '\'');  // (built in steps: GCC 12 warns -Wrestrict on "'" + string)
  quoted += p.string();
  quoted += '\'';
  return quoted;
}

// `riemlab ARGS` run in `dir`.
ProcessRun run_in(const fs::path& dir, const std::string& arguments,
                  const std::string& binary = RIEMLAB_BINARY) {
  return test::run_process("cd " + shell_quoted(dir) + " && " + shell_quoted(binary) + " " + arguments);
}

struct Png {
  int width = 0, height = 0;
};

// Width and height of a PNG file that decodes, or 0 x 0.
Png png_size(const fs::path& path) {
  Png png;
  int channels = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &png.width, &png.height, &channels, 4);
  if (pixels == nullptr) return {};
  stbi_image_free(pixels);
  return png;
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The figure names `riemlab figures --list` prints, one per line.
std::vector<std::string> figure_names() {
  const ProcessRun list = test::run_process(std::string(RIEMLAB_BINARY) + " figures --list");
  REQUIRE(list.exit_code == 0);
  std::vector<std::string> names;
  std::istringstream lines(list.out);
  for (std::string line; std::getline(lines, line);) names.push_back(line.substr(0, line.find(' ')));
  return names;
}

}  // namespace

TEST_CASE("figures, defaults: every figure as NAME.png and NAME.json, and the convergence table, in ./figures", "[app][subcommands]") {
  const Scratch scratch("figures");
  const ProcessRun r = run_in(scratch.dir, "figures --size 64x64 --quiet");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> names = figure_names();
  REQUIRE(names.size() >= 16);
  std::set<std::string> expected;
  for (const std::string& name : names) {
    expected.insert(name + ".png");
    expected.insert(name + ".json");
    INFO(name);
    CHECK(png_size(scratch.dir / "figures" / (name + ".png")).height == 64);
    const json::Value numbers = json::parse_file((scratch.dir / "figures" / (name + ".json")).string());
    CHECK(numbers.contains("cameras"));
  }
  expected.insert("convergence.json");  // the iterations table of every operation (issue 13)
  expected.insert("convergence.png");
  CHECK(names_in(scratch.dir / "figures") == expected);  // and nothing else (no temporary file)
  CHECK(contains(r.out, std::to_string(names.size()) + " figures and the convergence table in " +
                            (scratch.dir / "figures").string() + "/"));
}

TEST_CASE("render, defaults: a scene file to a PNG", "[app][subcommands]") {
  const Scratch scratch("render");
  const std::string scene = test::source_path("assets/scenes/product_of_three.json");
  const ProcessRun run = run_in(scratch.dir, "render " + shell_quoted(scene) + " -o out.png --size 96x64");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const Png png = png_size(scratch.dir / "out.png");
  CHECK(png.width == 96);
  CHECK(png.height == 64);
  CHECK(names_in(scratch.dir) == std::set<std::string>{"out.png"});
  CHECK(run.out.starts_with("wrote out.png (96x64)"));
}

TEST_CASE("gui: --help, and without a display a message and exit 1", "[app][subcommands]") {
  const Scratch scratch("gui");
  const ProcessRun help = run_in(scratch.dir, "gui --help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.starts_with("usage: riemlab gui"));
  CHECK(contains(help.out, "--screenshot OUT.png"));
  CHECK(contains(help.out, "found: "));  // where the assets are

  const ProcessRun no_display = test::run_process(
      "cd " + shell_quoted(scratch.dir) + " && env -u DISPLAY -u WAYLAND_DISPLAY " +
      shell_quoted(RIEMLAB_BINARY) + " gui --frames 2 --screenshot view.png");
  CHECK(no_display.exit_code == 1);
  CHECK(contains(no_display.err, "no display"));
  CHECK(contains(no_display.err, "riemlab figures"));
  CHECK(names_in(scratch.dir).empty());
}

TEST_CASE("crossval, defaults: 495 splits of the bundled demonstrations", "[app][subcommands]") {
  const Scratch scratch("crossval");
  const ProcessRun r = run_in(scratch.dir, "crossval");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "data: "));
  CHECK(contains(r.out, "18 demonstrations at 6 locations"));
  CHECK(contains(r.out, "splits: 495"));
  CHECK(contains(r.out, "median "));
  CHECK(names_in(scratch.dir).empty());  // writes nothing unless asked

  const ProcessRun files = run_in(scratch.dir, "crossval --threads 2 --out errors.json --boxplot box.png");
  INFO(files.err);
  REQUIRE(files.exit_code == 0);
  const json::Value doc = json::parse_file((scratch.dir / "errors.json").string());
  CHECK(doc["splits"].size() == 495);
  CHECK(png_size(scratch.dir / "box.png").width == 1024);
  CHECK(names_in(scratch.dir) == std::set<std::string>{"box.png", "errors.json"});
}

TEST_CASE("bimanual-data, defaults: ./pouring.csv, the bundled data set byte for byte", "[app][subcommands]") {
  const Scratch scratch("bimanual_data");
  const ProcessRun r = run_in(scratch.dir, "bimanual-data");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out == "wrote pouring.csv: 18 demonstrations x 100 samples\n");
  CHECK(names_in(scratch.dir) == std::set<std::string>{"pouring.csv"});
  CHECK(read_text(scratch.dir / "pouring.csv") == read_text(test::source_path("assets/bimanual/pouring.csv")));

  const ProcessRun small = run_in(scratch.dir, "bimanual-data --out small.csv --samples 5 --per-location 1");
  CHECK(small.exit_code == 0);
  CHECK(small.out == "wrote small.csv: 6 demonstrations x 5 samples\n");
}

TEST_CASE("demo: a product and a conditioning, every estimate converged", "[app][subcommands]") {
  const Scratch scratch("demo");
  const ProcessRun r = run_in(scratch.dir, "demo");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(contains(r.out, "Product of two Gaussians"));
  CHECK(contains(r.out, "Conditioning N(x | t)"));
  std::size_t converged = 0;
  for (std::size_t at = r.out.find("converged in"); at != std::string::npos;
       at = r.out.find("converged in", at + 1))
    ++converged;
  CHECK(converged == 2 + 6);  // 2 products, 3 times x with and without transport
  CHECK(!contains(r.out, "NOT converged"));
  CHECK(names_in(scratch.dir).empty());
}

TEST_CASE("a copied program reads the assets beside it, not the source tree's", "[app][subcommands][assets]") {
  const Scratch scratch("moved");
  const fs::path root = scratch.dir / "checkout";
  fs::create_directories(root / "build" / "app");
  const fs::path binary = root / "build" / "app" / "riemlab";
  fs::copy_file(RIEMLAB_BINARY, binary);
  fs::copy(test::source_path("assets"), root / "assets", fs::copy_options::recursive);
  const ProcessRun help = run_in(scratch.dir, "figures --help", binary.string());
  CHECK(help.exit_code == 0);
  CHECK(contains(help.out, "found: " + (root / "assets").string()));
  CHECK(contains(help.out, "(default: " + (root / "assets" / "figures").string() + ")"));
  const ProcessRun figures = run_in(scratch.dir, "figures --only fig1b --size 64x64 --out out", binary.string());
  INFO(figures.err);
  CHECK(figures.exit_code == 0);
  CHECK(png_size(scratch.dir / "out" / "fig1b.png").width == 64);

  // Without assets anywhere it looks, it says where it looked.
  fs::remove_all(root / "assets");
  const ProcessRun lost = run_in(scratch.dir, "figures --only fig1b --out out2", binary.string());
  CHECK(lost.exit_code == 1);
  CHECK(contains(lost.err, "cannot find riemlab's assets folder"));
  CHECK(contains(lost.err, (root / "build" / "app" / "assets").string()));
  CHECK(contains(lost.err, "RIEMLAB_ASSETS"));
  const ProcessRun told = test::run_process("cd " + shell_quoted(scratch.dir) + " && RIEMLAB_ASSETS=" +
                                            shell_quoted(test::source_path("assets")) + " " +
                                            shell_quoted(binary) + " figures --only fig1b --size 64x64 --out out3");
  CHECK(told.exit_code == 0);
}
