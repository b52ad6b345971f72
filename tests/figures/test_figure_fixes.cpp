// The defects issue 26 lists, figure by figure, each held by a check that fails if it returns:
// the convergence table's footnotes, Fig. 3b's spheres, Fig. 7's marks, Fig. 8a's labels and tip
// ellipses, Fig. 8b's colour map and text, Fig. 9's labels, Fig. 4b's rotated Gaussian, the notes
// of Figs. 1a, 2a, 5a and 6. (What every figure shares is test_figure_style.cpp.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "scenes/figures/canvas.hpp"
#include "scenes/figures/convergence.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/framing.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "render/label_layout.hpp"
#include "tests/figures/figure_fixture.hpp"
#include "tests/figures/image_checks.hpp"
#include "tests/support/reference.hpp"

using namespace riemlab;
using namespace riemlab::figures;
using namespace riemlab::figures::test;
using riemlab::test::vec;

namespace {

const Figure& convergence() {
  static const Figure table = [] {
    std::vector<Figure> figures;
    for (const FigureEntry& entry : registry()) figures.push_back(build(entry.name));
    return convergence_figure(figures);
  }();
  return table;
}

// The labels of a figure's panel whose text contains `part`.
std::vector<const render::Label*> labels_with(const Figure& f, const std::string& part, int panel = -1) {
  std::vector<const render::Label*> out;
  for (std::size_t i = 0; i < f.panels.size(); ++i)
    if (panel < 0 || static_cast<int>(i) == panel)
      for (const render::Label& l : f.panels[i].labels)
        if (l.text.find(part) != std::string::npos) out.push_back(&l);
  return out;
}

// The labels of a figure anchored at points (not placed in pixels) whose text is `text`.
std::vector<const render::Label*> point_labels(const Figure& f, const std::string& text) {
  std::vector<const render::Label*> out;
  for (const render::Scene& panel : f.panels)
    for (const render::Label& l : panel.labels)
      if (l.anchor_world && l.text == text) out.push_back(&l);
  return out;
}

// All the text of a figure's notes (gray text placed in pixels), line after line, joined.
std::string notes_of(const Figure& f) {
  std::string all;
  for (const render::Scene& panel : f.panels) {
    std::vector<const render::Label*> lines;
    for (const render::Label& l : panel.labels)
      if (!l.anchor_world && l.color == style::kSecondaryInk) lines.push_back(&l);
    std::stable_sort(lines.begin(), lines.end(),
                     [](const render::Label* a, const render::Label* b) { return a->pixel.y() < b->pixel.y(); });
    for (const render::Label* l : lines) all += l->text + " ";
  }
  return all;
}

bool same_colour(const render::Color& a, const render::Color& b) { return (a - b).head<3>().norm() < 1e-3f; }

}  // namespace

// ---- the convergence table ----

TEST_CASE("convergence: every footnote mark has its footnote, whole, inside the picture", "[figures][fixes]") {
  const Figure& f = convergence();
  const json::Value& layout = f.numbers["layout_design_pixels"];
  const int width = static_cast<int>(std::lround(f.design_height * f.aspect)), height = static_cast<int>(f.design_height);
  const render::Scene& panel = f.panels[0];
  const std::vector<render::PlacedLabel> placed = render::layout_labels(panel, panel.camera, {width, height});
  std::set<std::string> marks;
  for (const json::Value& row : layout["rows"].as_array())
    if (!row["mark"].string().empty()) marks.insert(row["mark"].string());
  // The notes the rows cite: those of the fig9 rows (once missing) among them.
  CHECK(marks.size() >= 6);
  std::set<std::string> footnoted;
  for (const json::Value& note : layout["footnotes"].as_array()) {
    const std::string mark = note["mark"].string();
    footnoted.insert(mark);
    INFO("footnote " << mark);
    // Drawn: its mark, and its lines, which put together are its whole text, inside the picture.
    std::string drawn;
    bool mark_drawn = false;
    // The footnotes are under the table and its axis.
    const double below = layout["rows"].as_array().back()["centre_y"].number() + 60.0;
    for (std::size_t i = 0; i < panel.labels.size(); ++i) {
      const render::Label& l = panel.labels[i];
      if (placed[i].box.min().y() < below) continue;
      if (l.text == mark && placed[i].box.min().x() < 40.0f) mark_drawn = true;
      if (placed[i].box.min().x() > 40.0f && l.color == style::kSecondaryInk &&
          note["text"].string().find(l.text) != std::string::npos && l.text.size() > 8) {
        drawn += (drawn.empty() ? "" : " ") + l.text;
        CHECK(placed[i].box.max().y() <= height);
        CHECK(placed[i].box.max().x() <= width);
      }
    }
    CHECK(mark_drawn);
    CHECK(drawn == note["text"].string());
  }
  CHECK(marks == footnoted);
  // A mark is a letter in a column of its own, not a number beside a count ("0/1 (1)").
  for (const json::Value& row : layout["rows"].as_array()) CHECK(std::regex_match(row["mark"].string(), std::regex("[a-z]?")));
  for (const render::Label& l : panel.labels) CHECK_FALSE(std::regex_search(l.text, std::regex(R"([0-9]+/[0-9]+ \()")));
  // The table grew to hold them.
  CHECK(f.design_height > 1024.0);
}

TEST_CASE("convergence: the rows' descriptions are whole", "[figures][fixes]") {
  const Figure& f = convergence();
  std::string all;
  for (const render::Label& l : f.panels[0].labels) all += l.text + " ";
  for (const json::Value& row : f.numbers["rows"].as_array()) {
    INFO(row["what"].string());
    CHECK(all.find("…") == std::string::npos);
    // Each word of the description is drawn (the text may be wrapped over lines).
    std::size_t at = 0;
    const std::string what = row["what"].string();
    while (at < what.size()) {
      const std::size_t space = what.find(' ', at);
      const std::string word = what.substr(at, space == std::string::npos ? std::string::npos : space - at);
      CHECK(all.find(word) != std::string::npos);
      if (space == std::string::npos) break;
      at = space + 1;
    }
  }
}

// ---- Fig. 3b: two whole spheres ----

TEST_CASE("fig3b: both spheres whole inside their panels, the same size, level", "[figures][fixes]") {
  const Figure f = build("fig3b");
  const int height = 1024, width = 2048;
  double radius[2], centre_y[2];
  for (int i : {0, 1}) {
    const render::Scene scene = fitted_panel(f, i, width, height);
    const render::Viewport viewport = panel_rect(2, i, width, height).viewport;
    render::Scene sphere_only;
    sphere_only.camera = scene.camera;
    const auto box = drawing_box(sphere_only, viewport);
    REQUIRE(box);
    INFO("panel " << i << ": the sphere spans x " << box->min().x() << " to " << box->max().x());
    CHECK(box->min().x() > 10.0f);
    CHECK(box->max().x() < viewport.width - 10.0f);
    if (i == 1) CHECK(box->max().x() < render::colorbar_box(scene, viewport)->min().x());
    radius[i] = 0.5 * box->sizes().y();
    centre_y[i] = box->center().y();
  }
  CHECK(radius[0] == Approx(radius[1]).epsilon(0.01));
  CHECK(centre_y[0] == Approx(centre_y[1]).margin(1.0));
}

// ---- Fig. 7 ----

TEST_CASE("fig7: red marks outliers everywhere, orange the disjoint splits, + marks apart", "[figures][fixes]") {
  const Rendered& r = rendered("fig7");
  const render::Scene& scene = r.figure.panels[0];
  // Orange is only ever a diamond (a split whose validation locations are absent from training);
  // red is never one: one colour, one meaning.
  for (const render::Marker& m : scene.markers) {
    if (same_colour(m.color, palette::orange)) CHECK(m.shape == render::MarkerShape::diamond);
    if (same_colour(m.color, palette::red)) CHECK(m.shape == render::MarkerShape::ring);
  }
  for (const render::Label& l : scene.labels) CHECK_FALSE(same_colour(l.color, palette::orange));
  // Every far outlier is circled in the strip too, where it is a split like the others.
  const json::Value& far = r.figure.numbers["far_outliers"];
  int rings = 0;
  for (const render::Marker& m : scene.markers) rings += m.shape == render::MarkerShape::ring;
  CHECK(rings == 2 * far["count"].integer() + 1);  // the box's, the strip's, the legend's
  // The outliers' + marks are apart: they can be counted (they stacked into one bar).
  const json::Value& marks = r.figure.numbers["layout_design_pixels"]["outlier_marks_x_y"];
  for (std::size_t i = 0; i < marks.size(); ++i)
    for (std::size_t j = i + 1; j < marks.size(); ++j) {
      const Eigen::Vector2d a = vec<2>(marks.at(i)), b = vec<2>(marks.at(j));
      CHECK(std::max(std::abs(a.x() - b.x()), std::abs(a.y() - b.y())) >= 18.0 - 1e-9);
    }
  // The "far outliers" label is beside them: within the vertical span of the far outliers.
  const auto label = point_labels(r.figure, "far outliers");
  REQUIRE(!label.empty());
  const double lo = r.figure.numbers["y_axis_rad"]["low"].number(), hi = r.figure.numbers["y_axis_rad"]["high"].number();
  const auto plot = r.figure.numbers["layout_design_pixels"]["plot_left_top_right_bottom"].numbers(4);
  const auto py = [&](double v) { return plot[3] - (v - lo) / (hi - lo) * (plot[3] - plot[1]); };
  const double y = 1024.0 * (1.0 - label.front()->anchor_world->z());
  CHECK(y < py(far["lowest"].number()));
  CHECK(y > py(far["highest"].number()));
  // The note compares with the paper's numbers.
  CHECK(notes_of(r.figure).find("The paper: median about 0.15 rad") != std::string::npos);
}

TEST_CASE("fig7: no grid line runs through a label at the box's side", "[figures][fixes]") {
  const Figure f = build("fig7");
  const int size = 1024;
  render::Image image = renderer().draw(f, size, size);
  const render::Scene scene = fitted_panel(f, 0, size, size);
  const std::vector<render::PlacedLabel> placed = render::layout_labels(scene, scene.camera, {size, size});
  const Eigen::Vector4f grid = palette::light_gray;
  int side_labels = 0;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const std::string& text = scene.labels[i].text;
    if (text.rfind("Q1", 0) != 0 && text.rfind("Q3", 0) != 0 && text.rfind("median", 0) != 0 &&
        text.rfind("whisker", 0) != 0)
      continue;
    ++side_labels;
    int grid_pixels = 0;
    const Eigen::AlignedBox2f& b = placed[i].box;
    for (int y = static_cast<int>(b.min().y()); y < static_cast<int>(b.max().y()); ++y)
      for (int x = static_cast<int>(b.min().x()); x < static_cast<int>(b.max().x()); ++x)
        grid_pixels += colour_distance(image, x, y, grid) <= 2;
    INFO(text << ": " << grid_pixels << " pixels of a grid line");
    CHECK(grid_pixels < 5);
  }
  CHECK(side_labels == 5);
}

// ---- Fig. 8a ----

TEST_CASE("fig8a: each hand's name points at its mean, no tip ellipse is seen edge-on", "[figures][fixes]") {
  const Figure f = build("fig8a");
  const json::Value& n = f.numbers;
  const render::Scene scene = fitted_panel(f, 0, 2048, 1024);
  for (const auto& [name, key] : {std::pair{"left hand (L)", "left_drawn"}, std::pair{"right hand (R)", "right_drawn"}}) {
    const auto l = labels_with(f, name);
    REQUIRE(l.size() == 1);
    REQUIRE(l.front()->anchor_world);
    CHECK((l.front()->anchor_world->cast<double>() - vec<3>(n[key]["mean_position_m"])).norm() < 1e-6);
    // Every tip's ellipse lies in the plane across its axis: seen at least 20 degrees off edge-on.
    const Eigen::Vector3d mean = vec<3>(n[key]["mean_position_m"]);
    for (const json::Value& tip : n[key]["axis_tips"].as_array()) {
      const Eigen::Vector3d axis = (vec<3>(tip["tip_m"]) - mean).normalized();
      const Eigen::Vector3d towards_eye = (scene.camera.eye() - vec<3>(tip["tip_m"])).normalized();
      INFO(key << " " << tip["axis"].string());
      CHECK(std::abs(axis.dot(towards_eye)) > std::sin(20.0 * M_PI / 180.0));
    }
  }
  // The gray paths are named in the notes.
  CHECK(notes_of(f).find("paths") != std::string::npos);
}

// ---- Fig. 8b ----

TEST_CASE("fig8b: a diverging map, legible values, the axes' names in the heading", "[figures][fixes]") {
  const Figure f = build("fig8b");
  // White at 0, blue below, red above, darker further out.
  const render::Color zero = style::diverging(0.0), low = style::diverging(-1.0), high = style::diverging(1.0);
  CHECK(zero.head<3>().minCoeff() > 0.95f);
  CHECK(low.z() > low.x() + 0.3f);
  CHECK(high.x() > high.z() + 0.3f);
  CHECK(style::diverging(-0.5).head<3>().sum() > low.head<3>().sum());
  CHECK(style::diverging(0.5).head<3>().sum() > high.head<3>().sum());
  // Every value fits its cell, at the style's smallest size or more, readable on its colour.
  const double cell = f.numbers["layout_design_pixels"]["cell"].number();
  int values = 0;
  for (const render::Label& l : f.panels[0].labels)
    if (std::regex_match(l.text, std::regex("(\u2212)?[01]\\.[0-9][0-9]"))) {
      ++values;
      CHECK(l.size >= style::kSmallestText);
      CHECK(text_width(l.text, l.size) < cell - 4.0);
    }
  CHECK(values == 144);
  // The heading writes the coordinates as the axes do: x_L, not dx_L.
  CHECK(labels_with(f, "dx_").empty());
  CHECK(!labels_with(f, "(x_L, ω_L, x_R, ω_R)").empty());
}

// ---- Fig. 9 ----

TEST_CASE("fig9: each series is named in its curve's colour, its leader inside the sphere", "[figures][fixes]") {
  const Figure f = build("fig9");
  const auto with = point_labels(f, "with transport, Λ∥"), without = point_labels(f, "without transport, Λ");
  REQUIRE(with.size() == 1);
  REQUIRE(without.size() == 1);
  CHECK(same_colour(with.front()->color, palette::yellow));
  CHECK(same_colour(without.front()->color, palette::blue));
  const render::Scene scene = fitted_panel(f, 0, 1024, 1024);
  const std::vector<render::PlacedLabel> placed = render::layout_labels(scene, scene.camera, {1024, 1024});
  const std::vector<render::InkSegment> outline = render::sphere_outline(scene, scene.camera, {1024, 1024});
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i].leader) continue;
    INFO(scene.labels[i].text);
    const auto& [a, b] = *placed[i].leader;
    for (const render::InkSegment& s : outline) {
      // The leader does not cross the sphere's outline: a short one, on one side of it.
      const Eigen::Vector2f d = b - a, e = s.b - s.a;
      const float den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-6f) continue;
      const Eigen::Vector2f w = s.a - a;
      const float t = (w.x() * e.y() - w.y() * e.x()) / den, u = (w.x() * d.y() - w.y() * d.x()) / den;
      CHECK_FALSE((t > 0.0f && t < 1.0f && u >= 0.0f && u <= 1.0f));
    }
  }
}

// ---- Fig. 4b, notes ----

TEST_CASE("fig4b: 4a's rotated Gaussian is drawn and named in blue, as in 4a", "[figures][fixes]") {
  const Figure a = build("fig4a"), b = build("fig4b");
  for (const Figure* f : {&a, &b}) {
    INFO(f->name);
    const auto l = labels_with(*f, "N(μ_A, AΣAᵀ)");
    REQUIRE(l.size() == 1);
    CHECK(same_colour(l.front()->color, palette::blue));
    const Eigen::Vector3d mean = vec<3>(f->numbers["rotated_gaussian"]["mean"]);
    int blue = 0;
    for (const render::Polyline& p : f->panels[0].polylines)
      if (p.closed && same_colour(p.color, palette::blue)) {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3f& x : p.points) centre += x.cast<double>() / static_cast<double>(p.points.size());
        blue += (centre.normalized() - mean).norm() < 0.05;
      }
    CHECK(blue == 2);  // its 1 and 2 σ ellipses
  }
}

TEST_CASE("figs 1a, 2a, 5a, 6: the notes say what the colours and marks mean", "[figures][fixes]") {
  CHECK(notes_of(build("fig1a")).find("red: the geodesics") != std::string::npos);
  CHECK(notes_of(build("fig1a")).find("blue:") != std::string::npos);
  CHECK(notes_of(build("fig2a")).find("red, green: the first and second vectors") != std::string::npos);
  const std::string five = notes_of(build("fig5a"));
  CHECK(five.find("black: its first axis") != std::string::npos);
  CHECK(five.find("gray: its second") != std::string::npos);
  const Figure six = build("fig6");
  const std::string notes = notes_of(six);
  CHECK(notes.find("thin gray: the q_R the data's generator gives there") != std::string::npos);
  CHECK(notes.find("over the demonstrated area") != std::string::npos);
  CHECK(labels_with(six, "inside)").empty());  // "mean error 0.121 rad (0.121 inside)"
  // Its three columns have the gray headings of every other figure's panels.
  for (const std::string heading : {"demonstration 4", "reproduction", "at a new location"}) {
    INFO(heading);
    int found = 0;
    for (const render::Label& l : six.panels[0].labels)
      if (!l.anchor_world && l.text.rfind(heading, 0) == 0 && l.pixel.y() < 200.0f) {
        ++found;
        CHECK(l.size == style::kHeadingSize);
        CHECK(l.color == style::kSecondaryInk);
      }
    CHECK(found == 1);
  }
}

TEST_CASE("fig6 in a view narrower than its panel is drawn whole, its text with it", "[figures][fixes]") {
  const Figure f = build("fig6");
  REQUIRE(panel_aspect(f) > 1.2);  // 1.5: wider than the explorer's view beside its panel
  const render::Viewport view{880, 800};
  // The markers (the hands' positions), as fitted_for draws them for the panel's aspect, or for a
  // square panel as before: then the third column falls off the right edge.
  const auto widest = [&](double aspect) {
    const render::Scene s = fitted_for(f.panels.at(0), view, view.height, f.design_height, aspect);
    double most = 0.0;
    for (const render::Marker& m : s.markers) {
      const std::optional<Eigen::Vector2d> q = s.camera.project(m.position.cast<double>(), view);
      REQUIRE(q);
      most = std::max(most, q->x());
    }
    return most;
  };
  CHECK(widest(panel_aspect(f)) < view.width);
  CHECK(widest(1.0) > view.width);
  // The labels placed in pixels (title, headings, notes) shrink with the drawing, and stay in it.
  const render::Scene s = fitted_for(f.panels.at(0), view, view.height, f.design_height, panel_aspect(f));
  const double band = view.height * view.aspect() / panel_aspect(f);  // the drawing's height
  int placed = 0;
  for (const render::Label& l : s.labels) {
    if (l.anchor_world) continue;
    CAPTURE(l.text);
    ++placed;
    CHECK(l.pixel.x() + text_width(l.text, l.size) <= view.width);
    CHECK(l.pixel.y() >= 0.5 * (view.height - band) - 1.0);
    CHECK(l.pixel.y() <= 0.5 * (view.height + band) + 1.0);
  }
  CHECK(placed >= 3);
}
