// Labels: the layout (render/label_layout.hpp) on small made-up scenes, and on every figure: no
// label box overlaps another label, an automatically placed one covers no visible marker and no
// thick line; the text is the paper's mathematics in Unicode, every glyph of which the overlay's
// font has.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "scenes/figures/sphere_drawing.hpp"
#include "render/label_layout.hpp"
#include "render/text_metrics.hpp"
#include "tests/figures/figure_fixture.hpp"

using namespace riemlab;
using namespace riemlab::figures;
using namespace riemlab::figures::test;
using render::LabelPlacement;

namespace {

// Lines at least this wide (design pixels, for a picture 1024 high) count as thick.
constexpr float kThickDesignWidth = 3.0f;

render::Scene flat_scene() {
  render::Scene s;
  s.sphere.visible = false;
  s.camera.orthographic = true;
  s.camera.azimuth_deg = -90.0;
  s.camera.elevation_deg = 0.0;
  s.camera.target = Eigen::Vector3d::Zero();
  s.camera.ortho_height = 2.0;
  return s;
}

render::Label automatic(const std::string& text, const Eigen::Vector3f& at, float size = 20.0f) {
  render::Label l;
  l.text = text;
  l.anchor_world = at;
  l.size = size;
  l.placement = LabelPlacement::automatic;
  return l;
}

struct Problems {
  std::vector<std::string> list;
  void add(const std::string& s) { list.push_back(s); }
};

// What the layout test checks for one drawn panel: `scale` is the picture's height / 1024.
void check_panel(const render::Scene& scene, const render::Viewport& viewport, float scale, const std::string& where,
                 Problems& problems) {
  const std::vector<render::PlacedLabel> placed = render::layout_labels(scene, scene.camera, viewport);
  REQUIRE(placed.size() == scene.labels.size());
  const auto name = [&](std::size_t i) { return "'" + scene.labels[i].text + "'"; };
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i].shown) continue;
    for (std::size_t j = i + 1; j < placed.size(); ++j)
      if (placed[j].shown && render::overlap_area(placed[i].box, placed[j].box) > 0.0f)
        problems.add(where + ": label " + name(i) + " overlaps label " + name(j));
  }
  const std::vector<render::MarkerDisc> markers = render::visible_markers(scene, scene.camera, viewport);
  const std::vector<render::InkSegment> ink =
      render::visible_segments(scene, scene.camera, viewport, std::max(0.5f, 2.0f * scale));
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i].shown || scene.labels[i].placement != LabelPlacement::automatic) continue;
    for (const render::MarkerDisc& m : markers)
      if (render::box_meets_disc(placed[i].box, m.centre, m.radius)) {
        problems.add(where + ": label " + name(i) + " covers a marker at (" + std::to_string(m.centre.x()) + ", " +
                     std::to_string(m.centre.y()) + ")");
        break;
      }
    for (const render::InkSegment& s : ink)
      if (s.width >= kThickDesignWidth * scale &&
          render::distance_box_to_segment(placed[i].box, s.a, s.b) < 0.5f * s.width) {
        problems.add(where + ": label " + name(i) + " covers a line " + std::to_string(s.width / scale) +
                     " design pixels wide at (" + std::to_string(s.a.x()) + ", " + std::to_string(s.a.y()) + ")");
        break;
      }
  }
}

}  // namespace

TEST_CASE("layout: two labels at one point are set apart, beside their marker", "[figures][labels]") {
  render::Scene s = flat_scene();
  render::Marker m;
  m.position = Eigen::Vector3f::Zero();
  m.size = 16.0f;
  s.markers.push_back(m);
  s.labels.push_back(automatic("g", Eigen::Vector3f::Zero()));
  s.labels.push_back(automatic("p_h = A_g^h(p_g)", Eigen::Vector3f::Zero()));
  const render::Viewport v{400, 400};
  const auto placed = render::layout_labels(s, s.camera, v);
  REQUIRE(placed.size() == 2);
  CHECK(placed[0].shown);
  CHECK(placed[1].shown);
  CHECK(render::overlap_area(placed[0].box, placed[1].box) == 0.0f);
  const Eigen::Vector2f centre(200.0f, 200.0f);
  for (const auto& p : placed) {
    CHECK_FALSE(render::box_meets_disc(p.box, centre, 8.0f));
    // Near the anchor: within a few label heights.
    const Eigen::Vector2f nearest = centre.cwiseMax(p.box.min()).cwiseMin(p.box.max());
    CHECK((nearest - centre).norm() < 4.0f * 20.0f);
  }
}

TEST_CASE("layout: a label moves off a thick line and stays in the picture", "[figures][labels]") {
  render::Scene s = flat_scene();
  // A thick vertical line through the anchor and a thick horizontal one just above it.
  render::Polyline vertical;
  vertical.points = {Eigen::Vector3f(0, 0, -1), Eigen::Vector3f(0, 0, 1)};
  vertical.width = 8.0f;
  s.polylines.push_back(vertical);
  render::Polyline horizontal;
  horizontal.points = {Eigen::Vector3f(-1, 0, 0.05f), Eigen::Vector3f(1, 0, 0.05f)};
  horizontal.width = 8.0f;
  s.polylines.push_back(horizontal);
  // And a label anchored near the right edge.
  s.labels.push_back(automatic("a long label text", Eigen::Vector3f(0, 0, 0)));
  s.labels.push_back(automatic("edge", Eigen::Vector3f(0.98f, 0, -0.5f)));
  const render::Viewport v{400, 400};
  const auto placed = render::layout_labels(s, s.camera, v);
  Problems problems;
  check_panel(s, v, 1.0f, "made-up scene", problems);
  CHECK(problems.list.empty());
  const Eigen::AlignedBox2f picture(Eigen::Vector2f::Zero(), Eigen::Vector2f(400.0f, 400.0f));
  for (const auto& p : placed) CHECK(picture.contains(p.box));
}

TEST_CASE("layout: a fixed label stays where its offset puts it", "[figures][labels]") {
  render::Scene s = flat_scene();
  render::Label l;
  l.text = "fixed";
  l.pixel = Eigen::Vector2f(30.0f, 50.0f);
  l.offset = Eigen::Vector2f::Zero();
  l.size = 20.0f;
  s.labels.push_back(l);
  const auto placed = render::layout_labels(s, s.camera, render::Viewport{200, 200});
  CHECK(placed[0].origin.isApprox(Eigen::Vector2f(30.0f, 30.0f)));
  CHECK(placed[0].box.max().y() == Approx(50.0f));
}

TEST_CASE("layout: the same scene at twice the size is laid out the same, twice as large", "[figures][labels]") {
  const Figure f = build("fig1a");
  const render::Viewport small{256, 256}, large{1024, 1024};
  const render::Scene a = fitted_for(f.panels[0], small, 256), b = fitted_for(f.panels[0], large, 1024);
  const auto pa = render::layout_labels(a, a.camera, small), pb = render::layout_labels(b, b.camera, large);
  REQUIRE(pa.size() == pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    INFO(f.panels[0].labels[i].text);
    CHECK(pa[i].shown == pb[i].shown);
    if (pa[i].shown) CHECK((4.0f * pa[i].box.min() - pb[i].box.min()).norm() < 6.0f);
  }
}

TEST_CASE("every figure's labels overlap no label, and cover no marker and no thick line", "[figures][labels]") {
  Problems problems;
  for (const FigureEntry& entry : registry()) {
    const Figure f = build(entry.name);
    for (const int height : {kPanelSize, 1024}) {
      const int width = static_cast<int>(std::lround(height * f.aspect));
      const int count = static_cast<int>(f.panels.size());
      for (int i = 0; i < count; ++i) {
        const PanelRect rect = panel_rect(count, i, width, height);
        const render::Scene scene = fitted_for(f.panels[i], rect.viewport, height);
        check_panel(scene, rect.viewport, static_cast<float>(height) / 1024.0f,
                    std::string(entry.name) + " panel " + std::to_string(i) + " at height " + std::to_string(height),
                    problems);
      }
    }
  }
  for (const std::string& p : problems.list) UNSCOPED_INFO(p);
  CHECK(problems.list.empty());
}

TEST_CASE("labels write the mathematics in Unicode, and the font has every glyph", "[figures][labels]") {
  const render::TextMetrics& metrics = render::TextMetrics::overlay();
  REQUIRE_FALSE(render::overlay_font_file().empty());  // fonts-dejavu-core (scripts/install-deps.sh)
  // ASCII spellings of the paper's symbols that must not appear in a label.
  const std::vector<std::string> ascii = {"mu_", "mu1", "mu2", "Sigma", "||", "omega", "rho", "N(mu", "R3 x", "S2 "};
  int checked = 0;
  for (const FigureEntry& entry : registry()) {
    const Figure f = build(entry.name);
    for (const render::Scene& panel : f.panels)
      for (const render::Label& l : panel.labels) {
        INFO(entry.name << ": '" << l.text << "'");
        for (const std::string& a : ascii) CHECK(l.text.find(a) == std::string::npos);
        for (const render::TextRun& run : render::parse_markup(l.text))
          for (char32_t c : render::decode_utf8(run.text)) {
            INFO("U+" << std::hex << static_cast<unsigned>(c));
            CHECK(metrics.has_glyph(c));
          }
        ++checked;
      }
  }
  CHECK(checked > 100);
  // The symbols the issue names are among the baked glyphs.
  for (char32_t c : {U'μ', U'Σ', U'∥', U'ω', U'∈', U'→', U'ℝ', U'²', U'ᵀ', U'ℬ', U'ℳ', U'‖', U'ρ', U'Λ'})
    CHECK(metrics.has_glyph(c));
}

TEST_CASE("markup: sub- and superscripts", "[figures][labels]") {
  using Kind = render::TextRun::Kind;
  const auto runs = render::parse_markup("A∥_g^h(p) μ_{A,b} x\\_1");
  REQUIRE(runs.size() == 6);
  CHECK(runs[0].text == "A∥");
  CHECK(runs[1].kind == Kind::subscript);
  CHECK(runs[1].text == "g");
  CHECK(runs[2].kind == Kind::superscript);
  CHECK(runs[2].stacked);
  CHECK(runs[3].text == "(p) μ");
  CHECK(runs[4].kind == Kind::subscript);
  CHECK(runs[4].text == "A,b");
  CHECK(runs[5].text == " x_1");  // an escaped _ is the character itself
  const auto escaped = render::parse_markup("x\\_1");
  REQUIRE(escaped.size() == 1);
  CHECK(escaped[0].text == "x_1");
  // Stacked scripts share their x; the layout's box holds both.
  const render::TextLayout t = render::layout_text("A_g^h", 20.0f);
  REQUIRE(t.runs.size() == 3);
  CHECK(t.runs[1].x == Approx(t.runs[2].x));
  CHECK(t.top < 0.0f);
  CHECK(t.bottom > 20.0f);
  CHECK(t.width == Approx(t.runs[1].x + std::max(render::TextMetrics::overlay().width("g", 14.0f),
                                                 render::TextMetrics::overlay().width("h", 14.0f))));
  // An unclosed group takes the rest; a trailing _ is text.
  CHECK(render::parse_markup("a_{bc").back().text == "bc");
  CHECK(render::parse_markup("a_").back().text == "a_");
  // Malformed UTF-8 is U+FFFD per byte, as Dear ImGui decodes it.
  CHECK(render::decode_utf8("\xff" "a") == std::vector<char32_t>{0xFFFD, U'a'});
}
