// The headless backend chosen at run time (render/headless_context.hpp): the rule as a pure
// function, and what this process's environment and build give. tests/render/CMakeLists.txt runs
// this binary (and the other offscreen tests) once as it is and once with RIEMLAB_HEADLESS=egl,
// so that both backends are tested on a machine that has both.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "render/egl_context.hpp"
#include "render/headless_context.hpp"
#include "render/offscreen_target.hpp"
#include "render/osmesa_context.hpp"
#include "render/renderer.hpp"
#include "tests/render/gl_fixture.hpp"

using namespace riemlab;
using render::HeadlessBackend;
using Order = std::vector<HeadlessBackend>;

TEST_CASE("headless: unset or auto means OSMesa where built, else EGL") {
  for (const auto& value : {std::optional<std::string_view>(), std::optional<std::string_view>(""),
                            std::optional<std::string_view>("auto"), std::optional<std::string_view>("AUTO")}) {
    CHECK(render::plan_headless(value, true, true).order == Order{HeadlessBackend::osmesa, HeadlessBackend::egl});
    CHECK_FALSE(render::plan_headless(value, true, true).forced);
    CHECK(render::plan_headless(value, false, true).order == Order{HeadlessBackend::egl});
    CHECK(render::plan_headless(value, true, false).order == Order{HeadlessBackend::osmesa});
    CHECK(render::plan_headless(value, false, false).order.empty());
  }
}

TEST_CASE("headless: RIEMLAB_HEADLESS=osmesa or egl forces one, without a fallback") {
  CHECK(render::plan_headless("egl", true, true).order == Order{HeadlessBackend::egl});
  CHECK(render::plan_headless("EGL", true, true).forced);
  CHECK(render::plan_headless("osmesa", true, true).order == Order{HeadlessBackend::osmesa});
  CHECK(render::plan_headless("OSMesa", true, true).order == Order{HeadlessBackend::osmesa});
  // The one asked for is not built in: nothing to try (make_headless_context says why).
  CHECK(render::plan_headless("osmesa", false, true).order.empty());
  CHECK(render::plan_headless("egl", true, false).order.empty());
}

TEST_CASE("headless: another value of RIEMLAB_HEADLESS is an error naming it") {
  try {
    (void)render::plan_headless("glx", true, true);
    FAIL("no error");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    CHECK(what.find("RIEMLAB_HEADLESS='glx'") != std::string::npos);
    CHECK(what.find("osmesa or egl") != std::string::npos);
  }
}

TEST_CASE("headless: this process gets the backend its environment asks for, and draws") {
  const char* asked = std::getenv("RIEMLAB_HEADLESS");
  const bool egl_asked = asked != nullptr && std::string(asked) == "egl";
  const bool osmesa = render::headless_built(HeadlessBackend::osmesa);
  const bool egl = render::headless_built(HeadlessBackend::egl);
  if (egl_asked && !egl) {
    CHECK_THROWS_WITH(render::make_headless_context(), Catch::Contains("built without EGL"));
    return;
  }
  // The default is OSMesa where it is built in.
  const std::string want = egl_asked || !osmesa ? "EGL" : "OSMesa";
  auto& context = test::gl_context();
  INFO(context.provider() << ": " << context.description());
  CHECK(context.provider().rfind(want, 0) == 0);
  if (want == "EGL") CHECK(context.provider() == "EGL surfaceless");  // no GPU here
  // It draws into a framebuffer object (the EGL context has no surface of its own).
  render::Renderer renderer(context.gl());
  render::OffscreenTarget target(context.gl(), {32, 32, 4, render::TargetFormat::rgba8});
  render::Scene scene;
  scene.sphere.visible = false;
  scene.background = render::rgba(0.2f, 0.4f, 0.6f);
  renderer.draw(scene, scene.camera, {32, 32});
  const render::Image image = target.read_rgba();
  CHECK(test::colour_distance(image, 16, 16, {0.2f, 0.4f, 0.6f}) <= 1);
  // What --help prints names it.
  CHECK(render::describe_headless_choice().find("headless rendering: " + want) != std::string::npos);
}

namespace {

// A 16x16 clear to `rgb` in `context`, read back at its centre.
int clear_error(render::GlContext& context, const Eigen::Vector3f& rgb) {
  context.make_current();
  render::Renderer renderer(context.gl());
  render::OffscreenTarget target(context.gl(), {16, 16, 4, render::TargetFormat::rgba8});
  render::Scene scene;
  scene.sphere.visible = false;
  scene.background = render::rgba(rgb.x(), rgb.y(), rgb.z());
  renderer.draw(scene, scene.camera, {16, 16});
  return test::colour_distance(target.read_rgba(), 8, 8, rgb);
}

}  // namespace

TEST_CASE("headless: EGL contexts one after another, and beside an OSMesa one, each draws") {
  if (!render::headless_built(HeadlessBackend::egl) || !render::headless_built(HeadlessBackend::osmesa)) {
    WARN("riemlab is built without one of the backends");
    return;
  }
  render::OsmesaContext osmesa;
  CHECK(clear_error(osmesa, {0.2f, 0.4f, 0.6f}) <= 1);
  {
    render::EglContext first;
    CHECK(clear_error(first, {0.6f, 0.2f, 0.4f}) <= 1);
  }
  render::EglContext second;  // its display was terminated with the first and is made again
  CHECK(clear_error(second, {0.4f, 0.6f, 0.2f}) <= 1);
  CHECK(clear_error(osmesa, {0.1f, 0.3f, 0.5f}) <= 1);
  CHECK(clear_error(second, {0.5f, 0.3f, 0.1f}) <= 1);
}
