// Fig. 8b of Sec. IV, drawn on a flat canvas (fig_bimanual.hpp): the 12x12 correlation matrix of
// the pose Gaussian (footnote 3), its manifold blocks x_L, omega_L, x_R, omega_R, and outlined in
// gray the correlations the reproduction P(q_R | x_R, q_L, x_L) uses (omega_R against the three
// inputs).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "scenes/figures/bimanual_common.hpp"
#include "scenes/figures/fig_bimanual.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/bimanual/bimanual_json.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "render/ticks.hpp"

namespace riemlab::figures {
namespace {

using detail::fixed;

// The cells of Fig. 8b: (r, c) spans [left + c cell, left + (c + 1) cell] x [top + r cell, ...].
struct MatrixGrid {
  double left = 150, top = 0, cell = 0;
  double cx(int c) const { return left + c * cell; }
  double cy(int r) const { return top + r * cell; }
};

constexpr float kNameSize = 24.0f;
const render::Color kOutline = render::rgba(0.3f, 0.3f, 0.32f);

// The 12 x 12 correlations in the diverging map, their values written if asked (a chart's matrix,
// render/chart_layout.hpp, as a scene file's); the manifold blocks (black lines between them,
// their names and indices at the left and on top); the correlations the reproduction uses,
// outlined (the paper's gray rectangles).
void draw_correlations(Canvas& canvas, const MatrixGrid& g, const bimanual::PoseModelSummary& s, bool values) {
  const render::Color ink = palette::black, index_ink = palette::dark_gray;
  constexpr float kIndexSize = style::kSmallestText;
  render::Chart chart;
  render::ChartMatrix& m = chart.matrix.emplace();
  m.rows = m.cols = 12;
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c) m.values.push_back(static_cast<float>(s.correlation(r, c)));
  m.colormap = render::Colormap::diverging;
  m.show_values = values;
  m.value_decimals = 2;
  chart.axis_color = ink;
  chart.font_size = style::kSmallestText;
  const double left = g.left, top = g.top, right = g.cx(12), bottom = g.cy(12);
  canvas.chart(chart, left, top, right, bottom, {.background = -1, .grid = 0, .data = 1, .ink = 1});
  for (const bimanual::MatrixBlock& b : s.blocks) {
    if (b.offset > 0) {
      canvas.line({{g.cx(b.offset), top}, {g.cx(b.offset), bottom}}, ink, 3.0f, 1);
      canvas.line({{left, g.cy(b.offset)}, {right, g.cy(b.offset)}}, ink, 3.0f, 1);
    }
    std::string name = b.name;  // "x_L": x with the subscript L
    if (name.rfind("omega", 0) == 0) name = "ω" + name.substr(5);
    const double mid = b.offset + 0.5 * b.size;
    canvas.text(name, left - 36, g.cy(0) + mid * g.cell, kNameSize, ink, 1.0, 0.5);
    canvas.text(name, g.cx(0) + mid * g.cell, top - kIndexSize - 12, kNameSize, ink, 0.5, 1.0);
    for (int k = 0; k < b.size; ++k) {
      canvas.text(std::to_string(k + 1), left - 10, g.cy(b.offset + k) + g.cell / 2, kIndexSize, index_ink, 1.0, 0.5);
      canvas.text(std::to_string(k + 1), g.cx(b.offset + k) + g.cell / 2, top - 6, kIndexSize, index_ink, 0.5, 1.0);
    }
  }
  for (const bimanual::MatrixRectangle& q : s.reproduction_blocks)
    canvas.line({{g.cx(q.col), g.cy(q.row)}, {g.cx(q.col + q.cols), g.cy(q.row)},
                 {g.cx(q.col + q.cols), g.cy(q.row + q.rows)}, {g.cx(q.col), g.cy(q.row + q.rows)}},
                kOutline, 7.0f, 2, false, true);
}

// The colour bar right of the matrix, -1 (blue) to 1 (red), ticks at round values.
void draw_correlation_bar(Canvas& canvas, const MatrixGrid& g) {
  const render::Color ink = palette::black;
  const double top = g.top, bottom = g.cy(12);
  const double bx0 = g.cx(12) + 34, bx1 = bx0 + 32;
  constexpr int strips = 64;
  for (int i = 0; i < strips; ++i)
    canvas.rectangle(bx0, top + (bottom - top) * i / strips, bx1, top + (bottom - top) * (i + 1) / strips,
                     style::diverging(1.0 - 2.0 * (i + 0.5) / strips));
  canvas.line({{bx0, top}, {bx1, top}, {bx1, bottom}, {bx0, bottom}}, ink, 1.5f, 1, false, true);
  const render::Ticks ticks = render::round_ticks(-1.0, 1.0, 5);
  for (double v : ticks.values) {
    const double y = bottom - (v + 1.0) / 2.0 * (bottom - top);
    canvas.line({{bx1, y}, {bx1 + 8, y}}, ink, 1.5f, 1);
    canvas.text(fixed(v, ticks.decimals), bx1 + 12, y, 20.0f, ink, 0.0, 0.5);
  }
  canvas.text("ρ", 0.5 * (bx0 + bx1), top - 10, kNameSize, ink, 0.5, 1.0);
}

// Fig. 8b: {"data": CSV path, "show_values": bool (true)}. The Gaussian depends on the data alone:
// fitted when read.
struct BimanualCorrelationParameters final : FigureParametersOf<BimanualCorrelationParameters> {
  FigureHeader header;
  std::shared_ptr<const BimanualData> data;
  bool values = true;                  // show_values: each coefficient written in its cell
  ConvergenceReport mle;               // the fit's report
  bimanual::PoseModelSummary summary;  // of the Gaussian of every demonstration

  Figure build() const override;
  void visit(ParameterVisitor& v) override { v.toggle(parameter_path("show_values"), values); }
};

}  // namespace

std::unique_ptr<FigureParameters> read_fig8b(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<BimanualCorrelationParameters>();
  out->header = read_header(config);
  out->data = read_bimanual_data(p);
  if (p.contains("show_values")) out->values = p["show_values"].as_bool();
  const Estimate<bimanual::Bimanual> fit = fit_bimanual_model(out->data->demonstrations);
  out->mle = fit.report;
  out->summary = bimanual::summarize_pose_model(fit.gaussian);
  return out;
}

Figure BimanualCorrelationParameters::build() const {
  const bimanual::PoseModelSummary& s = summary;

  Canvas canvas;
  render::Scene& scene = canvas.scene();
  style::add_title(scene, "Fig. 8b: correlations of the pose Gaussian on ℬ = ℝ³ × S³ × ℝ³ × S³");
  style::add_heading(scene, "ρ_{ij} = Σ_{ij} / (σ_iσ_j) over the tangent coordinates (x_L, ω_L, x_R, ω_R)");
  // Sec. IV: the left hand held horizontal, so its rotations about x2 and x3 correlate with nothing.
  double level = 0.0;
  for (int r : {4, 5})
    for (int c = 0; c < 12; ++c)
      if (c < 3 || c > 5) level = std::max(level, std::abs(s.correlation(r, c)));
  const double notes_top = style::add_notes(
      scene, {"on the block diagonal: within a manifold; off it: between manifolds",
              "the left hand held level: its ω_2, ω_3 have |ρ| ≤ " + fixed(level, 2) + " with every variable outside ω_L"});

  const double legend_y = notes_top - 34;
  MatrixGrid g;
  g.top = style::kTitleBottom + style::kHeadingPitch + 30 + kNameSize + 8 + style::kSmallestText + 6;
  g.cell = std::floor((legend_y - 40 - g.top) / 12.0);
  draw_correlations(canvas, g, s, values);
  draw_correlation_bar(canvas, g);
  // Legend of the outline.
  const double left = g.left;
  canvas.line({{left, legend_y - 12}, {left + 44, legend_y - 12}, {left + 44, legend_y + 12}, {left, legend_y + 12}},
              kOutline, 7.0f, 2, false, true);
  canvas.text("used by the reproduction P(q_R | x_R, q_L, x_L): ω_R against x_L, ω_L, x_R", left + 60, legend_y,
              22.0f, palette::black);

  Figure fig = make_figure(header, canvas.take(),
                           "The correlation matrix of the bimanual pose Gaussian "
                           "(Fig. 8b): manifold blocks, and in gray the blocks the "
                           "reproduction P(q_R | x_R, q_L, x_L) uses.");
  fig.numbers.set("data", data->path);
  fig.numbers.set("demonstrations", static_cast<int>(data->demonstrations.size()));
  fig.numbers.set("colormap", "diverging: -1 dark blue, 0 white, 1 dark red (render/colormap.hpp)");
  json::Value layout;  // cell (r, c) spans [left + c cell, left + (c + 1) cell] x [top + r cell, ...]
  layout.set("left", g.left);
  layout.set("top", g.top);
  layout.set("cell", g.cell);
  fig.numbers.set("layout_design_pixels", std::move(layout));
  fig.numbers.set("outline_colour", to_json(Eigen::Vector3d(kOutline.head<3>().cast<double>())));
  const json::Value summary = bimanual::to_json(s);
  for (const char* key : {"blocks", "reproduction_blocks", "correlation", "covariance"})
    fig.numbers.set(key, summary[key]);
  fig.numbers.set("left_level_rotations_max_abs_correlation_outside_omega_L", level);
  record_convergence(fig, "MLE", fitted_poses(*data), {mle},
                     kBimanualMleNote);
  return fig;
}

}  // namespace riemlab::figures
