// Ticks at round values (render/ticks.hpp) and the colour bar laid out with them
// (render/colorbar_layout.hpp).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "render/colorbar_layout.hpp"
#include "render/ticks.hpp"

using namespace riemlab;

TEST_CASE("round ticks: 1, 2 or 5 times a power of ten, at most seven, inside the range") {
  // Fig. 3a's range: -15.8 to -1.06 (its old ticks were -15.8, -12.1, -8.42, -4.74, -1.06).
  const render::Ticks a = render::round_ticks(-15.8, -1.06);
  CHECK(a.step == Approx(2.0));
  CHECK(a.values == std::vector<double>{-14, -12, -10, -8, -6, -4, -2});
  CHECK(a.decimals == 0);
  // Fig. 3b's: -21 to -15.5.
  CHECK(render::round_ticks(-21.0, -15.5).values == std::vector<double>{-21, -20, -19, -18, -17, -16});
  const render::Ticks c = render::round_ticks(-1.0, 1.0, 5);
  CHECK(c.values == std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0});
  CHECK(c.decimals == 1);
  const render::Ticks d = render::round_ticks(0.113, 0.695);
  CHECK(d.step == Approx(0.1));
  CHECK(d.values.front() == Approx(0.2));
  CHECK(d.values.back() == Approx(0.6));
  CHECK(render::round_ticks(0.0, 1.0).values.size() == 6);  // 0, 0.2, ..., 1
  CHECK(render::round_ticks(1.0, 1.0).values.empty());
  CHECK(render::round_ticks(0.0, std::nan("")).values.empty());
}

TEST_CASE("tick labels: a true minus sign, never -0") {
  CHECK(render::tick_label(-14.0, 0) == "\u221214");
  CHECK(render::tick_label(0.5, 1) == "0.5");
  CHECK(render::tick_label(-0.0001, 2) == "0.00");
  CHECK(render::tick_label(-0.5, 1) == "\u22120.5");
}

TEST_CASE("colour bar: ticks at round values within the bar, the whole inside the picture") {
  render::Scene scene;
  render::Heatmap h;
  h.low = -15.8f;
  h.high = -1.06f;
  h.colorbar_label = "log-likelihood";
  scene.sphere.heatmap = h;
  const render::Viewport viewport{1024, 1024};
  const auto c = render::colorbar_layout(scene, viewport);
  REQUIRE(c);
  REQUIRE(c->ticks.size() == 7);
  CHECK(c->ticks.front().text == "\u221214");
  for (const render::ColorbarTick& t : c->ticks) CHECK((t.y >= c->top && t.y <= c->bottom));
  CHECK(c->ticks.front().y > c->ticks.back().y);  // the high values at the top
  CHECK(c->box.min().x() >= 0.0f);
  CHECK(c->box.max().x() <= 1024.0f);
  scene.sphere.heatmap->colorbar = false;
  CHECK_FALSE(render::colorbar_layout(scene, viewport));
}
