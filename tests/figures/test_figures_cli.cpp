// `riemlab figures` on bad input: an unknown figure name, an output folder that cannot be
// written, a malformed scene file. Each gives a clear message and a non-zero exit, and leaves no
// file under a final name (NAME.png, NAME.json) that looks finished. The binary is run as a
// separate process (its path comes from the build: RIEMLAB_BINARY).
#include <catch2/catch.hpp>

#include <algorithm>
#include <utility>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scenes/figures/figure_config.hpp"
#include "render/headless_context.hpp"
#include "tests/support/process.hpp"

namespace fs = std::filesystem;

namespace {

using riemlab::test::ProcessRun;
using riemlab::test::read_text;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("riemlab_figures_cli_" + name + "_" +
                                                    std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

ProcessRun run(const std::string& arguments) {
  return riemlab::test::run_process(std::string(RIEMLAB_BINARY) + " figures " + arguments);
}

// The names of the files in `dir`.
std::vector<std::string> written(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

}  // namespace

// Width and height from a PNG's IHDR chunk.
std::pair<int, int> png_size(const fs::path& path) {
  const std::string bytes = read_text(path);
  REQUIRE(bytes.size() > 24);
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) | (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) | static_cast<unsigned char>(bytes[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

TEST_CASE("figures: a good run writes NAME.png, NAME.json and the convergence table, nothing else",
          "[figures][cli]") {
  const fs::path dir = scratch("good");
  const ProcessRun r = run("--only fig1b --size 96x96 --out " + (dir / "out").string());
  INFO(r.err);
  CHECK(r.exit_code == 0);
  std::vector<std::string> files = written(dir / "out");
  std::sort(files.begin(), files.end());
  CHECK(files == std::vector<std::string>{"convergence.json", "convergence.png", "fig1b.json", "fig1b.png"});
  CHECK(r.out.find("fig1b.png") != std::string::npos);
  CHECK(png_size(dir / "out" / "fig1b.png") == std::pair<int, int>{96, 96});
  fs::remove_all(dir);
}

TEST_CASE("figures: default sizes per figure, --scale for print, --svg", "[figures][cli]") {
  const fs::path dir = scratch("scale");
  const ProcessRun r = run("--only fig3a fig7 --scale 0.25 --svg --out " + (dir / "out").string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // Fig. 3a's two panels: 2:1 by default (2048 x 1024), a quarter of it here.
  CHECK(png_size(dir / "out" / "fig3a.png") == std::pair<int, int>{512, 256});
  CHECK(png_size(dir / "out" / "fig7.png") == std::pair<int, int>{256, 256});
  // The chart is all vectors; the 3-D figure embeds its raster under vector text.
  const std::string chart = read_text(dir / "out" / "fig7.svg");
  CHECK(chart.rfind("<?xml", 0) == 0);
  CHECK(chart.find("<image") == std::string::npos);
  CHECK(chart.find("<text") != std::string::npos);
  CHECK(chart.find("Fig. 7: cross-validation") != std::string::npos);
  CHECK(chart.find("</svg>") != std::string::npos);
  const std::string sphere = read_text(dir / "out" / "fig3a.svg");
  CHECK(sphere.find("<image") != std::string::npos);
  CHECK(sphere.find("data:image/png;base64,") != std::string::npos);
  CHECK(sphere.find(">Fig. 3a: the product of two Gaussians on S², one mode</text>") != std::string::npos);
  CHECK(sphere.find(">log-likelihood</text>") != std::string::npos);  // the colour bar, as vectors
  CHECK(fs::exists(dir / "out" / "convergence.svg"));
  fs::remove_all(dir);
}

TEST_CASE("figures: --scale out of range, or a picture too large", "[figures][cli]") {
  const ProcessRun zero = run("--scale 0");
  CHECK(zero.exit_code == 2);
  CHECK(zero.err.find("--scale: expected a number in [0.25, 8], got '0'") != std::string::npos);
  CHECK(run("--scale two").exit_code == 2);
  const fs::path dir = scratch("too_large");
  const ProcessRun big = run("--only fig3a --size 4096x4096 --scale 4 --out " + (dir / "out").string());
  CHECK(big.exit_code == 2);
  CHECK(big.err.find("16384x16384") != std::string::npos);
  CHECK(written(dir / "out").empty());  // checked before anything is drawn
  fs::remove_all(dir);
}

TEST_CASE("figures: an unknown figure name", "[figures][cli]") {
  const fs::path dir = scratch("unknown");
  const ProcessRun r = run("--only fig1a fig42 --out " + (dir / "out").string());
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("unknown figure 'fig42'") != std::string::npos);
  CHECK(r.err.find("fig1a") != std::string::npos);  // the known names are listed
  CHECK(written(dir / "out").empty());
  fs::remove_all(dir);
}

TEST_CASE("figures: an output folder that cannot be written", "[figures][cli]") {
  const fs::path dir = scratch("unwritable");
  SECTION("a folder that cannot be created") {
    const ProcessRun r = run("--only fig1b --size 64x64 --out /proc/forbidden/figures");
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("/proc/forbidden/figures") != std::string::npos);
  }
  SECTION("a path that is a file") {
    std::ofstream(dir / "a_file") << "not a folder";
    const ProcessRun r = run("--only fig1b --size 64x64 --out " + (dir / "a_file").string());
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("is not a folder") != std::string::npos);
    CHECK(read_text(dir / "a_file") == "not a folder");
  }
  SECTION("a final name that cannot be replaced: no half-written pair is left") {
    fs::create_directories(dir / "out" / "fig1b.png");  // a folder where the PNG should go
    const ProcessRun r = run("--only fig1b --size 64x64 --out " + (dir / "out").string());
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("fig1b") != std::string::npos);
    CHECK(written(dir / "out") == std::vector<std::string>{"fig1b.png"});  // only the folder
    CHECK(fs::is_directory(dir / "out" / "fig1b.png"));
  }
  fs::remove_all(dir);
}

TEST_CASE("figures: a malformed scene file", "[figures][cli]") {
  const fs::path dir = scratch("malformed");
  const fs::path scenes = dir / "scenes";
  fs::create_directories(scenes);
  for (const auto& e : fs::directory_iterator(riemlab::figures::default_figure_dir()))
    fs::copy_file(e.path(), scenes / e.path().filename());
  const std::string args = "--only fig1b fig3a --size 64x64 --scenes " + scenes.string() +
                           " --out " + (dir / "out").string();

  SECTION("not JSON") {
    std::ofstream(scenes / "fig3a.json") << "{\"kind\": \"figure\",\n \"figure\": \"fig3a\",, }";
    const ProcessRun r = run(args);
    CHECK(r.exit_code != 0);
    // file:line:column of the error
    CHECK(r.err.find((scenes / "fig3a.json").string() + ":2:") != std::string::npos);
  }
  SECTION("a covariance that is not positive definite") {
    std::string text = read_text(scenes / "fig3a.json");
    const std::string from = "[[0.12, 0.04], [0.04, 0.06]]";
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), "[[0.12, 0.5], [0.5, 0.06]]");
    std::ofstream(scenes / "fig3a.json") << text;
    const ProcessRun r = run(args);
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("fig3a.json") != std::string::npos);
    CHECK(r.err.find("gaussians[0].covariance") != std::string::npos);
    CHECK(r.err.find("not positive definite") != std::string::npos);
  }
  SECTION("a missing parameter") {
    std::ofstream(scenes / "fig3a.json") << R"({"kind": "figure", "figure": "fig3a", "parameters": {}})";
    const ProcessRun r = run(args);
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("missing key 'gaussians'") != std::string::npos);
  }
  SECTION("a scene file of another figure") {
    fs::copy_file(scenes / "fig1b.json", scenes / "fig3a.json", fs::copy_options::overwrite_existing);
    const ProcessRun r = run(args);
    CHECK(r.exit_code != 0);
    CHECK(r.err.find("expected 'fig3a'") != std::string::npos);
  }
  // Every configuration is checked before anything is drawn: not even the good fig1b is written.
  CHECK(written(dir / "out").empty());
  fs::remove_all(dir);
}

TEST_CASE("figures: bad arguments", "[figures][cli]") {
  const ProcessRun size = run("--size 10x");
  CHECK(size.exit_code == 2);
  CHECK(size.err.find("--size: expected WxH with sides in [32, 8192]") != std::string::npos);
  CHECK(run("--bogus").err.find("unknown argument '--bogus'") != std::string::npos);
  CHECK(run("--only").exit_code == 2);
}

TEST_CASE("figures: the headless backend, chosen by RIEMLAB_HEADLESS, in --help and in the JSON", "[figures][cli]") {
  using riemlab::render::HeadlessBackend;
  const std::string binary = RIEMLAB_BINARY;
  const bool osmesa = riemlab::render::headless_built(HeadlessBackend::osmesa);
  const bool egl = riemlab::render::headless_built(HeadlessBackend::egl);
  // The default: OSMesa where it is built in (Debian 12 builds both), else EGL.
  const std::string standard = osmesa ? "OSMesa" : "EGL";
  const ProcessRun help = riemlab::test::run_process("env -u RIEMLAB_HEADLESS " + binary + " figures --help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("headless rendering: " + standard) != std::string::npos);
  CHECK(help.out.find("RIEMLAB_HEADLESS=osmesa|egl") != std::string::npos);
  const ProcessRun top = riemlab::test::run_process("RIEMLAB_HEADLESS=egl " + binary + " --help");
  CHECK(top.exit_code == 0);
  CHECK(top.out.find(egl ? "headless rendering: EGL (RIEMLAB_HEADLESS)" : "headless rendering: none") != std::string::npos);
  const fs::path dir = scratch("headless");
  std::vector<std::pair<std::string, std::string>> runs;  // environment, backend recorded
  runs.emplace_back("env -u RIEMLAB_HEADLESS", osmesa ? "OSMesa" : "EGL surfaceless");
  if (osmesa) runs.emplace_back("env RIEMLAB_HEADLESS=osmesa", "OSMesa");
  if (egl) runs.emplace_back("env RIEMLAB_HEADLESS=egl", "EGL surfaceless");
  for (const auto& [variable, backend] : runs) {
    INFO(variable);
    const fs::path out = dir / backend;
    const ProcessRun r = riemlab::test::run_process(variable + " " + binary + " figures --only fig1b --size 64x64 --quiet --out '" +
                                                    out.string() + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    for (const char* name : {"fig1b.json", "convergence.json"}) {
      const riemlab::json::Value numbers = riemlab::json::parse(read_text(out / name), name);
      CHECK(numbers["renderer"]["backend"].string() == backend);
      CHECK(numbers["renderer"]["gl_renderer"].string().find("llvmpipe") != std::string::npos);
    }
  }
  // The same picture from both (llvmpipe draws them alike: docs/figures.md).
  if (osmesa && egl)
    CHECK(read_text(dir / "OSMesa" / "fig1b.png") == read_text(dir / "EGL surfaceless" / "fig1b.png"));
  // One that is not built in, asked for: an error saying so.
  if (!osmesa || !egl) {
    const ProcessRun missing = riemlab::test::run_process(std::string("RIEMLAB_HEADLESS=") + (osmesa ? "egl " : "osmesa ") +
                                                          binary + " figures --only fig1b --out '" + (dir / "missing").string() + "'");
    CHECK(missing.exit_code == 1);
    CHECK(missing.err.find("riemlab was built without") != std::string::npos);
  }
  // A value that names no backend: an error naming the variable, nothing written.
  const ProcessRun bad = riemlab::test::run_process("RIEMLAB_HEADLESS=glx " + binary + " figures --only fig1b --out '" +
                                                    (dir / "bad").string() + "'");
  CHECK(bad.exit_code == 1);
  CHECK(bad.err.find("RIEMLAB_HEADLESS='glx': expected osmesa or egl") != std::string::npos);
  CHECK(written(dir / "bad").empty());
  fs::remove_all(dir);
}
