// The chart layout (render/chart_layout.hpp), which the overlay and the figures' canvas both
// paint: ticks at round values at their data's pixel, every mark inside the chart's rectangle,
// categories, the stacked chart's switches, boxes clipped to the plot, matrix cells tiling it,
// and charts that cannot be drawn giving nothing rather than NaN.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "render/chart_layout.hpp"
#include "render/colormap.hpp"
#include "render/text_metrics.hpp"
#include "render/ticks.hpp"

using namespace riemlab::render;
using Catch::Matchers::WithinAbs;
using Kind = ChartMark::Kind;

namespace {

Chart plain_chart() {
  Chart c;
  c.origin = {20.0f, 30.0f};
  c.size = {400.0f, 300.0f};
  c.x_range = {0.0f, 10.0f};
  c.y_range = {-1.0f, 1.0f};
  return c;
}

std::vector<ChartMark> texts(const ChartLayout& l) {
  std::vector<ChartMark> out;
  for (const ChartMark& m : l.marks)
    if (m.kind == Kind::text) out.push_back(m);
  return out;
}

// The box a text's mark covers.
struct Box {
  float x0, y0, x1, y1;
};
Box box_of(const ChartMark& m) {
  const float w = layout_text(m.text, m.size).width;
  const float x0 = m.a.x() - m.align_x * w, y0 = m.a.y() - m.align_y * m.size;
  return {x0, y0, x0 + w, y0 + m.size};
}

bool finite(const ChartMark& m) { return m.a.allFinite() && m.b.allFinite() && std::isfinite(m.width); }

}  // namespace

TEST_CASE("a chart's ticks sit at round values, each at its value's pixel", "[render][chart]") {
  Chart c = plain_chart();
  c.y_ticks = 5;
  const ChartLayout l = layout_chart(c);
  REQUIRE(l.plot);
  const PlotArea& a = *l.plot;
  const Ticks yt = round_ticks(-1.0, 1.0, 5);  // -1, -0.5, 0, 0.5, 1
  REQUIRE(yt.values.size() == 5);
  int y_texts = 0, grid = 0;
  for (const ChartMark& m : l.marks) {
    if (m.kind == Kind::segment && m.stratum == ChartMark::Stratum::grid) {
      ++grid;
      CHECK(m.a.x() == a.left);
      CHECK(m.b.x() == a.right);
    }
    if (m.kind != Kind::text || m.align_x != 1.0f) continue;  // the y values are right-aligned
    const double v = yt.values[static_cast<std::size_t>(y_texts++)];
    CHECK(m.text == tick_label(v, yt.decimals));
    CHECK_THAT(m.a.y(), WithinAbs(a.py(static_cast<float>(v)), 1e-3));
    CHECK(m.a.x() < a.left);
  }
  CHECK(y_texts == 5);
  CHECK(grid == 5);  // horizontal lines only: x_grid is off
  // The plot's map: the ranges' corners at the plot's corners.
  CHECK(a.pixel({0.0, -1.0}).isApprox(Eigen::Vector2d(a.left, a.bottom)));
  CHECK(a.pixel({10.0, 1.0}).isApprox(Eigen::Vector2d(a.right, a.top)));
}

TEST_CASE("every tick value and label of a chart lies inside its rectangle", "[render][chart]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int trial = 0; trial < 300; ++trial) {
    Chart c;
    c.origin = {200.0f * u(rng), 200.0f * u(rng)};
    c.size = {180.0f + 500.0f * u(rng), 150.0f + 400.0f * u(rng)};
    const float x0 = 2000.0f * (u(rng) - 0.5f), y0 = 2000.0f * (u(rng) - 0.5f);
    c.x_range = {x0, x0 + std::pow(10.0f, 4.0f * u(rng) - 2.0f)};
    c.y_range = {y0, y0 + std::pow(10.0f, 4.0f * u(rng) - 2.0f)};
    c.x_ticks = 2 + static_cast<int>(6 * u(rng));
    c.y_ticks = 2 + static_cast<int>(6 * u(rng));
    c.font_size = 10.0f + 10.0f * u(rng);
    if (trial % 2 == 1) c.y_label = "rad", c.x_label = "t";
    if (trial % 4 == 3) c.title = "error";
    const ChartLayout l = layout_chart(c);
    CAPTURE(trial, c.x_range.x(), c.x_range.y(), c.y_range.x(), c.y_range.y(), c.size.x(), c.font_size);
    REQUIRE(l.plot);
    for (const ChartMark& m : l.marks) {
      REQUIRE(finite(m));
      if (m.kind != Kind::text) {
        CHECK(m.a.x() >= c.origin.x() - 1e-3f);
        CHECK(m.b.x() <= c.origin.x() + c.size.x() + 1e-3f);
        continue;
      }
      const Box b = box_of(m);
      CHECK(b.x0 >= c.origin.x() - 0.5f);
      CHECK(b.x1 <= c.origin.x() + c.size.x() + 0.5f);
      CHECK(b.y0 >= c.origin.y() - 0.5f);
      CHECK(b.y1 <= c.origin.y() + c.size.y() + 0.5f);
    }
  }
}

TEST_CASE("categories, the x grid and a chart stacked above another", "[render][chart]") {
  Chart c = plain_chart();
  c.x_range = {0.5f, 2.5f};
  c.x_tick_labels = {"left", "right", "beyond the range"};
  const ChartLayout l = layout_chart(c);
  REQUIRE(l.plot);
  std::vector<std::string> under;
  for (const ChartMark& m : texts(l))
    if (m.a.y() > l.plot->bottom) {
      under.push_back(m.text);
      if (m.text == "left") CHECK_THAT(m.a.x(), WithinAbs(l.plot->px(1.0f), 1e-3));
      if (m.text == "right") CHECK_THAT(m.a.x(), WithinAbs(l.plot->px(2.0f), 1e-3));
    }
  CHECK(under == std::vector<std::string>{"left", "right"});  // the third is at x = 3, outside

  Chart stacked = plain_chart();
  stacked.x_grid = true;
  stacked.x_axis_ticks = false;
  const ChartLayout s = layout_chart(stacked);
  REQUIRE(s.plot);
  int vertical_grid = 0;
  for (const ChartMark& m : s.marks) {
    if (m.kind == Kind::segment && m.stratum == ChartMark::Stratum::grid && m.a.x() == m.b.x()) ++vertical_grid;
    // Nothing under the x axis but its line.
    if (m.kind == Kind::text) CHECK(m.a.y() <= s.plot->bottom);
    if (m.kind == Kind::segment) CHECK(std::max(m.a.y(), m.b.y()) <= s.plot->bottom + 1e-3f);
  }
  CHECK(vertical_grid == static_cast<int>(round_ticks(0.0, 10.0, 5).values.size()));
}

TEST_CASE("a chart that cannot be drawn gives no marks, or only its axes", "[render][chart]") {
  Chart c = plain_chart();
  c.font_size = 0.0f;
  CHECK(layout_chart(c).marks.empty());
  c = plain_chart();
  c.origin = {std::nanf(""), 0.0f};
  CHECK(layout_chart(c).marks.empty());
  c = plain_chart();
  c.y_range = {1.0f, 1.0f};  // an empty range: the axis lines, no ticks, no plot
  c.boxes.push_back(ChartBox{});
  const ChartLayout l = layout_chart(c);
  CHECK_FALSE(l.plot);
  CHECK(l.plot_marks.empty());
  CHECK(texts(l).empty());
  for (const ChartMark& m : l.marks) CHECK(finite(m));
  c = plain_chart();
  c.size = {30.0f, 30.0f};  // no room for a plot inside
  CHECK_FALSE(layout_chart(c).plot);
}

TEST_CASE("a box far outside the ranges is clipped away, one inside is kept", "[render][chart]") {
  Chart c = plain_chart();
  ChartBox inside;
  inside.x = 5.0f;
  inside.half_width = 1.0f;
  inside.whisker_low = -0.8f, inside.q1 = -0.2f, inside.median = 0.1f, inside.q3 = 0.3f, inside.whisker_high = 0.9f;
  inside.outliers = {0.95f, 1e30f};
  ChartBox outside = inside;
  outside.x = 1e20f;
  c.boxes = {inside, outside};
  const ChartLayout l = layout_chart(c);
  REQUIRE(l.plot);
  const PlotArea& a = *l.plot;
  int kept = 0, rings = 0;
  for (const ChartMark& m : l.plot_marks) {
    REQUIRE(finite(m));
    const std::optional<ChartMark> clipped = clip_to_plot(m, a);
    if (!clipped) continue;
    ++kept;
    rings += clipped->kind == Kind::ring;
    for (const Eigen::Vector2f& p : {clipped->a, clipped->b}) {
      CHECK(p.x() >= a.left - 1e-3f);
      CHECK(p.x() <= a.right + 1e-3f);
      CHECK(p.y() >= a.top - 1e-3f);
      CHECK(p.y() <= a.bottom + 1e-3f);
    }
  }
  // The inside box: 2 whiskers, 2 caps, the fill, 4 sides, the median, the one outlier in range.
  CHECK(kept == 11);
  CHECK(rings == 1);
}

TEST_CASE("clip_to_plot cuts a segment at the plot's edge", "[render][chart]") {
  PlotArea a;
  a.left = 0, a.right = 100, a.top = 0, a.bottom = 50;
  ChartMark m;
  m.kind = Kind::segment;
  m.a = {-50.0f, 25.0f}, m.b = {50.0f, 25.0f};
  const std::optional<ChartMark> c = clip_to_plot(m, a);
  REQUIRE(c);
  CHECK(c->a.isApprox(Eigen::Vector2f(0.0f, 25.0f)));
  CHECK(c->b.isApprox(Eigen::Vector2f(50.0f, 25.0f)));
  m.a = {-50.0f, -5.0f}, m.b = {150.0f, -5.0f};  // above the plot
  CHECK_FALSE(clip_to_plot(m, a));
  m.kind = Kind::rectangle;
  m.a = {90.0f, 40.0f}, m.b = {200.0f, 300.0f};
  const std::optional<ChartMark> r = clip_to_plot(m, a);
  REQUIRE(r);
  CHECK(r->b.isApprox(Eigen::Vector2f(100.0f, 50.0f)));
}

TEST_CASE("a matrix's cells tile its rectangle, row 0 at the top", "[render][chart]") {
  Chart c = plain_chart();
  ChartMatrix m;
  m.rows = 2, m.cols = 3;
  m.values = {-1, 0, 1, 0.5f, -0.5f, 0};
  m.show_values = true;
  c.matrix = m;
  const ChartLayout l = layout_chart(c);
  CHECK_FALSE(l.plot);
  std::vector<ChartMark> cells;
  for (const ChartMark& k : l.marks)
    if (k.kind == Kind::rectangle && k.stratum == ChartMark::Stratum::grid) cells.push_back(k);
  REQUIRE(cells.size() == 6);
  double area = 0.0;
  for (const ChartMark& k : cells) area += (k.b.x() - k.a.x()) * (k.b.y() - k.a.y());
  const ChartMark& first = cells.front();
  const ChartMark& last = cells.back();
  CHECK_THAT(area, WithinAbs((last.b.x() - first.a.x()) * (last.b.y() - first.a.y()), 1e-2));
  CHECK(first.a.y() < cells[3].a.y());  // row 1 below row 0
  const std::vector<ChartMark> values = texts(l);
  REQUIRE(values.size() == 6);
  CHECK(values.front().text == "-1");
}

TEST_CASE("a correlation matrix: the diverging map, white text on dark cells, fixed decimals", "[render][chart]") {
  Chart c = plain_chart();
  ChartMatrix m;
  m.rows = 1, m.cols = 3;
  m.values = {-1.0f, 0.0f, 0.5f};
  m.colormap = Colormap::diverging;
  m.show_values = true;
  m.value_decimals = 2;
  c.matrix = m;
  // On a rectangle the figure chose: the cells tile it exactly.
  const ChartLayout l = layout_chart(c, 100.0f, 50.0f, 400.0f, 150.0f);
  std::vector<ChartMark> cells;
  for (const ChartMark& k : l.marks)
    if (k.kind == Kind::rectangle) cells.push_back(k);
  REQUIRE(cells.size() == 3);
  CHECK(cells.front().a.isApprox(Eigen::Vector2f(100.0f, 50.0f)));
  CHECK(cells.back().b.isApprox(Eigen::Vector2f(400.0f, 150.0f)));
  CHECK(cells[0].colour.z() > cells[0].colour.x() + 0.3f);       // -1: blue
  CHECK(cells[1].colour.head<3>().minCoeff() > 0.95f);             // 0: white
  CHECK(cells[2].colour.x() > cells[2].colour.z() + 0.2f);       // 0.5: red
  const std::vector<ChartMark> values = texts(l);
  REQUIRE(values.size() == 3);
  CHECK(values[0].text == "\u22121.00");  // a true minus sign, two decimals
  CHECK(values[1].text == "0.00");
  CHECK(values[0].colour.head<3>().minCoeff() == 1.0f);  // white on dark blue
  CHECK(values[1].colour.head<3>().maxCoeff() == 0.0f);  // black on white
  // The map itself: blue to white to red, symmetric in lightness.
  CHECK(colormap(Colormap::diverging, 0.5f).minCoeff() > 0.95f);
  CHECK(colormap(Colormap::diverging, 0.0f).z() > colormap(Colormap::diverging, 0.0f).x());
  CHECK(colormap(Colormap::diverging, 1.0f).x() > colormap(Colormap::diverging, 1.0f).z());
  CHECK(colormap_name(Colormap::diverging) == "diverging");
}
