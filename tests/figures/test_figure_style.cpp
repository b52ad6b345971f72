// The figure style every figure follows (scenes/figures/figure_style.hpp, docs/figures.md "Style"),
// checked on every figure and on the convergence table: how text writes equations and ranges,
// the sizes of text, one title and gray headings, nothing cut at a panel's edge, no label over
// another label, a leader or a line, no empty band across a picture. Each check is shown to fail
// on what the figures used to draw (issue 26), on a made-up picture or text.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "scenes/figures/convergence.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/camera_json.hpp"
#include "render/colorbar_layout.hpp"
#include "render/label_layout.hpp"
#include "tests/figures/figure_fixture.hpp"
#include "tests/figures/image_checks.hpp"
#include "tests/figures/style_checks.hpp"

using namespace riemlab;
using namespace riemlab::figures;
using namespace riemlab::figures::test;

namespace {

// Every figure of the registry and the convergence table of them all, as built.
const std::vector<Figure>& all_figures() {
  static const std::vector<Figure> figures = [] {
    std::vector<Figure> out;
    for (const FigureEntry& entry : registry()) out.push_back(build(entry.name));
    out.push_back(convergence_figure(out));
    return out;
  }();
  return figures;
}

// A figure drawn at the tests' height (256), at its own aspect.
const render::Image& picture(const Figure& f) {
  static std::map<std::string, render::Image> cache;
  auto it = cache.find(f.name);
  if (it == cache.end()) {
    const int height = kPanelSize, width = static_cast<int>(std::lround(height * f.aspect));
    it = cache.emplace(f.name, renderer().draw(f, width, height)).first;
  }
  return it->second;
}

struct DrawnPanel {
  std::string where;
  render::Scene scene;
  render::Viewport viewport;
  float scale;  // pixels per design pixel
};

// Every panel of every figure as drawn at its design size and at the tests' size.
std::vector<DrawnPanel> drawn_panels() {
  std::vector<DrawnPanel> out;
  for (const Figure& f : all_figures())
    for (const double height : {f.design_height, double{kPanelSize}}) {
      const int h = static_cast<int>(std::lround(height)), w = static_cast<int>(std::lround(height * f.aspect));
      const int count = static_cast<int>(f.panels.size());
      for (int i = 0; i < count; ++i)
        out.push_back({f.name + " panel " + std::to_string(i) + " at height " + std::to_string(h),
                       fitted_panel(f, i, w, h), panel_rect(count, i, w, h).viewport,
                       static_cast<float>(h / f.design_height)});
    }
  return out;
}

std::string quoted(const render::Label& l) { return "'" + l.text + "'"; }

}  // namespace

// ---- text ----

TEST_CASE("style: equations as eq. (N) and eqs. (N)–(M), ranges with en dashes, no code names", "[figures][style]") {
  int checked = 0;
  for (const Figure& f : all_figures())
    for (const render::Scene& panel : f.panels)
      for (const render::Label& l : panel.labels) {
        INFO(f.name << ": " << quoted(l));
        CHECK(text_style_problems(l.text).empty());
        ++checked;
      }
  CHECK(checked > 300);
  // The style's own writing.
  CHECK(style::eq(12) == "eq. (12)");
  CHECK(style::eqs(13, 15) == "eqs. (13)\u2013(15)");
  CHECK(style::eqs({12, 16}) == "eqs. (12) and (16)");
  CHECK(style::number(-0.3, 2) == "\u22120.30");
  CHECK(text_style_problems(style::eqs(13, 15) + ", " + style::range(2, 5)).empty());
}

TEST_CASE("style: the text checks catch what the figures used to write", "[figures][style]") {
  for (const char* old : {"rings: starts of the product's Gauss-Newton (eqs. 13-15)",
                          "GMR P_j(x | t) in each frame (eqs. 19-25)", "red: Σ_{A,b}, transported (eq. 27)",
                          "each GMM moved with its frame by eqs. (26)-(27)",
                          "dotted blue: the geodesic through the outer blue means",
                          "Gauss-Newton iterations to |Δ| < 1e-10", "in 2-5",
                          "the product of the Gaussians from parameters.initial",
                          "not reported by the engine (engine/mixture/em.hpp)"}) {
    INFO(old);
    CHECK_FALSE(text_style_problems(old).empty());
  }
}

TEST_CASE("style: no text smaller than the style's smallest, one title, headings and notes gray", "[figures][style]") {
  for (const Figure& f : all_figures()) {
    INFO(f.name);
    int titles = 0;
    for (std::size_t i = 0; i < f.panels.size(); ++i)
      for (const render::Label& l : f.panels[i].labels) {
        INFO(quoted(l) << " at " << l.size << " design pixels");
        CHECK(l.size >= style::kSmallestText);
        if (l.anchor_world) continue;
        // Text placed in pixels is a title, a heading or a note, each in the style's size.
        const bool title = l.size == style::kTitleSize && l.color == style::kInk;
        const bool gray = l.size == style::kHeadingSize && l.color == style::kSecondaryInk;
        CHECK((title || gray));
        titles += title;
        const FigureEntry* entry = find_figure(f.name);
        const std::string prefix = entry && entry->beyond_paper ? "Beyond the paper: " : "Fig. " + f.name.substr(3) + ": ";
        if (title && f.name != "convergence") CHECK(l.text.rfind(prefix, 0) == 0);
      }
    CHECK(titles == 1);
  }
}

// ---- labels: inside their panel, clear of each other, of leaders and of lines ----

TEST_CASE("style: every label lies inside its panel, 4 design pixels from its edges", "[figures][style]") {
  std::vector<std::string> problems;
  for (const DrawnPanel& p : drawn_panels()) {
    const std::vector<render::PlacedLabel> placed = render::layout_labels(p.scene, p.scene.camera, p.viewport);
    const float margin = 4.0f * p.scale;
    const Eigen::AlignedBox2f inside(Eigen::Vector2f::Constant(margin),
                                     Eigen::Vector2f(p.viewport.width - margin, p.viewport.height - margin));
    for (std::size_t i = 0; i < placed.size(); ++i)
      if (placed[i].shown && !inside.contains(placed[i].box)) problems.push_back(p.where + ": " + quoted(p.scene.labels[i]));
  }
  for (const std::string& s : problems) UNSCOPED_INFO(s);
  CHECK(problems.empty());
}

TEST_CASE("style: no label overlaps another or a leader, and a leader stops short of its label", "[figures][style]") {
  std::vector<std::string> problems;
  int leaders = 0;
  for (const DrawnPanel& p : drawn_panels()) {
    const std::vector<render::PlacedLabel> placed = render::layout_labels(p.scene, p.scene.camera, p.viewport);
    for (std::size_t i = 0; i < placed.size(); ++i) {
      if (!placed[i].shown) continue;
      const std::string name = p.where + ": " + quoted(p.scene.labels[i]);
      for (std::size_t j = i + 1; j < placed.size(); ++j)
        if (placed[j].shown && render::overlap_area(placed[i].box, placed[j].box) > 0.0f)
          problems.push_back(name + " overlaps " + quoted(p.scene.labels[j]));
      if (!placed[i].leader) continue;
      ++leaders;
      const auto& [from, to] = *placed[i].leader;
      const float gap = 0.9f * render::kLeaderGap * p.scene.labels[i].size;
      if (render::distance_box_to_segment(placed[i].box, from, to) < gap)
        problems.push_back(name + ": its leader runs into it");
      for (std::size_t j = 0; j < placed.size(); ++j)
        if (j != i && placed[j].shown && render::distance_box_to_segment(placed[j].box, from, to) <= 0.0f)
          problems.push_back(name + ": its leader crosses " + quoted(p.scene.labels[j]));
    }
  }
  for (const std::string& s : problems) UNSCOPED_INFO(s);
  CHECK(problems.empty());
  CHECK(leaders > 0);
}

TEST_CASE("style: a placed label covers no line: curves, frames, planes' outlines, the sphere's outline",
          "[figures][style]") {
  std::vector<std::string> problems;
  for (const DrawnPanel& p : drawn_panels()) {
    if (p.scale < 1.0f) continue;  // at the design size, where every line is at least a pixel wide
    const std::vector<render::PlacedLabel> placed = render::layout_labels(p.scene, p.scene.camera, p.viewport);
    std::vector<render::InkSegment> ink = render::visible_segments(p.scene, p.scene.camera, p.viewport, 2.0f);
    const std::vector<render::InkSegment> outline = render::sphere_outline(p.scene, p.scene.camera, p.viewport);
    ink.insert(ink.end(), outline.begin(), outline.end());
    for (std::size_t i = 0; i < placed.size(); ++i) {
      if (!placed[i].shown || p.scene.labels[i].placement != render::LabelPlacement::automatic) continue;
      // Text over thin translucent lines (the demonstrations' paths of Fig. 8a) still reads.
      for (const render::InkSegment& s : ink)
        if (render::distance_box_to_segment(placed[i].box, s.a, s.b) < 0.5f * s.width) {
          problems.push_back(p.where + ": " + quoted(p.scene.labels[i]) + " covers a line " +
                             std::to_string(s.width) + " pixels wide at (" + std::to_string(s.a.x()) + ", " +
                             std::to_string(s.a.y()) + ")");
          break;
        }
    }
  }
  for (const std::string& s : problems) UNSCOPED_INFO(s);
  CHECK(problems.empty());
}

// ---- the pictures: nothing cut at a panel's edge, no empty band ----

TEST_CASE("style: no ink in the outermost pixels of any panel", "[figures][style]") {
  for (const Figure& f : all_figures()) {
    const render::Image& image = picture(f);
    const int count = static_cast<int>(f.panels.size());
    for (int i = 0; i < count; ++i) {
      const PanelRect rect = panel_rect(count, i, image.width, image.height);
      INFO(f.name << " panel " << i);
      CHECK(ink_at_edges(image, rect.x, rect.viewport.width, 2) == 0);
    }
  }
  // The check sees a drawing cut at a panel's side (Fig. 3b's right sphere was).
  render::Image cut{64, 32, std::vector<std::uint8_t>(64 * 32 * 4, 255)};
  for (int y = 10; y < 20; ++y) std::fill_n(cut.rgba.begin() + (y * 64 + 32) * 4, 12, std::uint8_t{0});
  CHECK(ink_at_edges(cut, 0, 32) == 0);
  CHECK(ink_at_edges(cut, 32, 32) > 0);
}

TEST_CASE("style: no empty band across a picture taller than 5% of it, margins under 6%", "[figures][style]") {
  for (const Figure& f : all_figures()) {
    const render::Image& image = picture(f);
    const EmptyBands b = empty_bands(image);
    INFO(f.name << ": widest empty band " << b.widest_inside << " rows, margins " << b.top << " and " << b.bottom
                << " of " << image.height);
    CHECK(b.widest_inside <= 0.05 * image.height);
    CHECK(b.top <= 0.06 * image.height);
    CHECK(b.bottom <= 0.06 * image.height);
  }
  // A band of 30 empty rows in 100 (the old Figs. 1a, 3a, 3b, 5a had 80-100 in 1024).
  render::Image banded{10, 100, std::vector<std::uint8_t>(10 * 100 * 4, 0)};
  std::fill(banded.rgba.begin() + 40 * 10 * 4, banded.rgba.begin() + 70 * 10 * 4, std::uint8_t{255});
  CHECK(empty_bands(banded).widest_inside == 30);
}

// ---- colour bars ----

TEST_CASE("style: colour bars have ticks at round values, with one number of decimals", "[figures][style]") {
  int bars = 0;
  for (const DrawnPanel& p : drawn_panels()) {
    const auto bar = render::colorbar_layout(p.scene, p.viewport);
    if (!bar) continue;
    ++bars;
    const render::Heatmap& h = *p.scene.sphere.heatmap;
    INFO(p.where << ": " << h.low << " to " << h.high);
    REQUIRE(bar->ticks.size() >= 4);
    // Equally spaced by 1, 2 or 5 times a power of ten, each a multiple of the step, inside the
    // range; written with the same number of decimals.
    const double step = bar->ticks[1].value - bar->ticks[0].value;
    const double power = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double m = step / power;
    CHECK((std::abs(m - 1.0) < 1e-9 || std::abs(m - 2.0) < 1e-9 || std::abs(m - 5.0) < 1e-9));
    const auto decimals = [](const std::string& t) {
      const std::size_t dot = t.find('.');
      return dot == std::string::npos ? 0 : static_cast<int>(t.size() - dot - 1);
    };
    for (const render::ColorbarTick& t : bar->ticks) {
      INFO(t.text);
      CHECK(std::abs(t.value / step - std::round(t.value / step)) < 1e-9);
      CHECK((t.value >= h.low - 1e-6 && t.value <= h.high + 1e-6));
      CHECK(decimals(t.text) == decimals(bar->ticks.front().text));
      CHECK(t.text.find('-') == std::string::npos);  // a true minus sign
    }
  }
  CHECK(bars >= 4);  // Figs. 3a and 3b, at two sizes
}

// ---- framing ----

TEST_CASE("style: framing fits the drawing, or keeps a camera it cannot frame", "[figures][style]") {
  // The shipped Fig. 1b is framed: the scene file's direction and distance, another zoom.
  json::Value config = load_figure_config(default_figure_dir(), "fig1b");
  const render::Camera given = scenes::camera_from_json(config["camera"]);
  const Figure framed = build("fig1b");
  CHECK(framed.panels[0].camera.azimuth_deg == given.azimuth_deg);
  CHECK(framed.panels[0].camera.distance == given.distance);
  CHECK(std::abs(framed.panels[0].camera.fov_deg - given.fov_deg) > 0.5);
  // An eye inside the sphere has no outline to fit: the scene file's camera is kept as it is.
  config["camera"].set("distance", 0.8);
  config = json::parse(json::dump(config), "fig1b.json");
  const Figure inside = build_figure(*find_figure("fig1b"), config, "fig1b.json");
  CHECK(inside.panels[0].camera.distance == 0.8);
  CHECK(inside.panels[0].camera.fov_deg == given.fov_deg);
  CHECK(inside.panels[0].camera.target == given.target);
}
