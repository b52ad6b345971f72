// The `riemlab render` command (app/cmd_render.cpp) run in-process: every example scene renders
// to a PNG of the right size that is not just the background; bad input gives errors.
// Set RIEMLAB_RENDER_TEST_OUT to a folder to keep the images for looking at.
#include <catch2/catch.hpp>

#include <stb_image.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "scenes/json_fields.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using Catch::Matchers::Contains;

namespace {

int run_command(const std::vector<std::string>& words) {
  std::vector<std::string_view> args(words.begin(), words.end());
  return app::run_render(args);
}

std::filesystem::path output_folder() {
  if (const char* keep = std::getenv("RIEMLAB_RENDER_TEST_OUT")) return keep;
  return std::filesystem::temp_directory_path();
}

}  // namespace

TEST_CASE("riemlab render draws every example scene to a PNG") {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::source_path("assets/scenes"))) {
    if (entry.path().extension() != ".json") continue;
    ++scenes;
    const auto out = output_folder() / (entry.path().stem().string() + ".png");
    INFO(entry.path());
    REQUIRE(run_command({entry.path().string(), "-o", out.string(), "--size", "320x240"}) == 0);
    int w = 0, h = 0, n = 0;
    unsigned char* pixels = stbi_load(out.c_str(), &w, &h, &n, 4);
    REQUIRE(pixels != nullptr);
    CHECK(w == 320);
    CHECK(h == 240);
    // Not a blank picture: many pixels differ from the top-left corner's (the background).
    int different = 0;
    for (int i = 0; i < w * h; ++i) {
      for (int c = 0; c < 3; ++c) {
        if (std::abs(pixels[i * 4 + c] - pixels[c]) > 16) {
          ++different;
          break;
        }
      }
    }
    stbi_image_free(pixels);
    CHECK(different > w * h / 10);
    if (std::getenv("RIEMLAB_RENDER_TEST_OUT") == nullptr) std::filesystem::remove(out);
  }
  CHECK(scenes >= 1);
}

TEST_CASE("riemlab render refuses bad arguments and malformed scene files") {
  const auto dir = std::filesystem::temp_directory_path();
  const auto out = (dir / "riemlab_cli_test.png").string();
  CHECK_THROWS_WITH(run_command({}), Contains("no scene file"));
  CHECK_THROWS_WITH(run_command({"x.json"}), Contains("no output"));
  CHECK_THROWS_WITH(run_command({"x.json", "-o", out, "--size", "12y4"}), Contains("--size"));
  CHECK_THROWS_WITH(run_command({"x.json", "-o", out, "--frobnicate"}), Contains("unknown argument '--frobnicate'"));
  CHECK(run_command({"--help"}) == 0);

  const auto bad = (dir / "riemlab_cli_test_bad.json").string();
  json::write_file_atomically(bad, R"({"gaussians": [{"name": "g", "mean": [0, 0, 1],
    "covariance": [[1, 2], [2, 1]]}]})");
  try {
    run_command({bad, "-o", out});
    FAIL("a malformed scene rendered");
  } catch (const scenes::SceneFileError& e) {
    CHECK_THAT(std::string(e.what()), Contains(bad));
    CHECK_THAT(std::string(e.what()), Contains("gaussians[0].covariance"));
  }
  CHECK_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(bad);
}
