// Each figure drawn at the test size and compared with its golden image in tests/figures/golden/
// (committed). Re-bless after an intended change of a figure with
//   ./scripts/bless-goldens.sh BUILD_DIR      (or: make bless)
// which runs this binary with RIEMLAB_BLESS_GOLDENS=1: it then writes the goldens instead.
//
// Tolerance. llvmpipe's output is bit-identical between runs and thread counts (RENDERING.md),
// so on the reference platform the difference is 0. The tolerance leaves room for what may
// legitimately move a little: another Mesa/LLVM build rounding a colour differently (a few
// levels of 255) or shifting an anti-aliased edge by a fraction of a pixel. 8/255 per channel
// absorbs rounding; 0.5% of the pixels (~330 of 256x256) is a few edges' worth of shifted
// anti-aliasing, while a real change (a moved marker, a different colour range, a missing line)
// changes far more than that.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <stb_image.h>

#include "tests/figures/figure_fixture.hpp"
#include "tests/figures/image_checks.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using namespace riemlab::figures;
using namespace riemlab::figures::test;

namespace {

constexpr int kChannelTolerance = 8;      // of 255
constexpr double kMaxDifferingShare = 0.005;

bool blessing() {
  const char* v = std::getenv("RIEMLAB_BLESS_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

std::filesystem::path golden_path(const std::string& name) {
  return riemlab::test::source_path("tests/figures/golden/" + name + ".png");
}

std::optional<render::Image> load_png(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return std::nullopt;
  render::Image image;
  image.width = w;
  image.height = h;
  image.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace

TEST_CASE("figures match their golden images", "[figures][golden]") {
  for (const FigureEntry& entry : registry()) {
    const std::string name(entry.name);
    INFO(name);
    const Rendered& r = rendered(name);
    if (blessing()) {
      render::write_png(golden_path(name), r.image);
      WARN("blessed " << golden_path(name).string());
      continue;
    }
    const std::optional<render::Image> golden = load_png(golden_path(name));
    INFO("golden " << golden_path(name).string()
                   << " (re-bless with ./scripts/bless-goldens.sh BUILD_DIR after an intended change)");
    REQUIRE(golden.has_value());
    const ImageDifference d = compare_images(r.image, *golden, kChannelTolerance);
    REQUIRE(d.same_size);
    INFO(d.differing << " pixels differ by more than " << kChannelTolerance << "/255 ("
                     << 100.0 * d.share << "%), largest difference " << d.largest);
    CHECK(d.share <= kMaxDifferingShare);
  }
}

TEST_CASE("the golden comparison notices a real change", "[figures][golden]") {
  // The same figure with one marker moved must fail the comparison: the tolerance is not so
  // loose that it accepts anything.
  const Rendered& r = rendered("fig1b");
  Figure changed = r.figure;
  REQUIRE(!changed.panels[0].markers.empty());
  // A marker moved across the sphere and a camera turned by 10 degrees: what a reader would call
  // a different picture.
  changed.panels[0].markers[0].position = Eigen::Vector3f(0.0f, 0.0f, 1.0f);
  changed.panels[0].markers[0].size *= 3.0f;
  changed.panels[0].camera.azimuth_deg += 10.0;
  const render::Image other = renderer().draw(changed, r.width(), r.height());
  const ImageDifference d = compare_images(r.image, other, kChannelTolerance);
  CHECK(d.share > kMaxDifferingShare);
}
