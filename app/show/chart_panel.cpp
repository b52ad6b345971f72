// An R^n factor of a show figure: one chart per coordinate (at most kMaxCoordinates), stacked,
// against the input (time) or the sample index, on the figures' flat canvas (scenes/figures/
// canvas.hpp): the demonstrations, the components as their 1 σ ellipses in (input, coordinate),
// the joint Gaussian's marginal (eq. (6) on R^2), and the reproduction with its ±2 σ band.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "scenes/figures/canvas.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "app/show/show_drawn.hpp"
#include "app/show/show_notes.hpp"
#include "render/ticks.hpp"

namespace riemlab::show {
namespace {

using Vec2 = Eigen::Vector2d;
using figures::Canvas;
namespace style = figures::style;

constexpr double kLeft = 150.0, kRight = 980.0;
constexpr double kNameBand = 30.0;    // each coordinate's name, above its chart
constexpr double kGap = 12.0;         // under each chart
constexpr double kBottomBand = 62.0;  // under the last: the input's tick values and its name
constexpr double kStrip = 80.0;       // sample-index charts: the components' bars, right of the data
constexpr int kMaxCoordinates = 6;
constexpr float kTickSize = style::kSmallestText;
constexpr float kNameSize = 22.0f;
enum Layer { kGrid = 0, kBand = 1, kData = 2, kModels = 3, kMean = 4, kConditioned = 5, kAxes = 6 };

// Values [low, high] to design pixels [from, to].
struct Scale {
  double low = 0.0, high = 1.0, from = 0.0, to = 1.0;
  double operator()(double v) const { return from + (v - low) / (high - low) * (to - from); }
};

// The range of what is drawn, padded by 6% each side.
struct Range {
  double low = std::numeric_limits<double>::infinity(), high = -std::numeric_limits<double>::infinity();
  void add(double v, double half = 0.0) {
    low = std::min(low, v - half);
    high = std::max(high, v + half);
  }
  Scale scale(double from, double to) const {
    double lo = low, hi = high;
    if (!(hi > lo)) {
      lo = std::isfinite(low) ? low - 1.0 : 0.0;
      hi = std::isfinite(high) ? high + 1.0 : 1.0;
    }
    const double pad = 0.06 * (hi - lo);
    return {lo - pad, hi + pad, from, to};
  }
};

struct Chart {
  int coordinate = 0;         // within the factor
  int point = 0, tangent = 0;  // its offsets in a point and in a tangent vector
  Scale x, y;
  double top = 0.0, bottom = 0.0;
};

double sd(const Eigen::MatrixXd& c, int i) { return std::sqrt(std::max(c(i, i), 0.0)); }

Range x_range(const Drawn& d) {
  Range r;
  for (const DrawnDemo& demo : d.demos)
    for (double v : demo.axis_values) r.add(v);
  if (d.reproduction)
    for (double v : d.reproduction->axis_values) r.add(v);
  const int axis = d.layout.axis;
  if (axis >= 0) {
    const int t = d.m.tangent_offset(axis), p = d.m.point_offset(axis);
    for (const DrawnModel& model : d.models)
      for (const Gaussian<Manifold>& g : model.gmm.components()) r.add(g.mean()[p], sd(g.covariance(), t));
    if (d.conditioned) r.add(d.conditioned->axis_values.front());
  }
  return r;
}

Range y_range(const Drawn& d, int factor, const Chart& c) {
  Range r;
  for (const DrawnDemo& demo : d.demos)
    for (Eigen::Index s = 0; s < demo.points.cols(); ++s) r.add(demo.points(c.point, s));
  for (const DrawnModel& model : d.models)
    for (const Gaussian<Manifold>& g : model.gmm.components()) r.add(g.mean()[c.point], sd(g.covariance(), c.tangent));
  for (const std::optional<Track>* track : {&d.reproduction, &d.conditioned}) {
    if (!*track) continue;
    const Track& t = **track;
    for (int s = 0; s < t.steps(); ++s)
      r.add(t.joint(c.point, s), t.is_output(factor) ? 2.0 * sd(t.covariance(factor, s), c.coordinate) : 0.0);
  }
  return r;
}

// The chart's axes and grid (a render::Chart laid out as a scene file's, render/chart_layout.hpp);
// only the last of the stacked charts writes the input's tick values and name.
void draw_grid(Canvas& canvas, const Chart& c, bool last, const std::string& axis_name) {
  render::Chart chart;
  chart.x_range = {static_cast<float>(c.x.low), static_cast<float>(c.x.high)};
  chart.y_range = {static_cast<float>(c.y.low), static_cast<float>(c.y.high)};
  chart.x_ticks = 7;
  chart.y_ticks = c.bottom - c.top < 170.0 ? 4 : 6;
  chart.x_grid = true;
  chart.x_axis_ticks = last;
  if (last) chart.x_label = axis_name;
  chart.axis_color = style::kInk;
  chart.font_size = kTickSize;
  canvas.chart(chart, c.x.from, c.top, c.x.to, c.bottom, {.background = kGrid - 1, .grid = kGrid, .data = kData, .ink = kAxes});
}

void draw_data(Canvas& canvas, const Chart& c, const Drawn& d) {
  for (const DrawnDemo& demo : d.demos) {
    std::vector<Vec2> line;
    for (Eigen::Index s = 0; s < demo.points.cols(); ++s)
      line.emplace_back(c.x(demo.axis_values[static_cast<std::size_t>(s)]), c.y(demo.points(c.point, s)));
    canvas.line(line, demo.colour, 1.5f, kData);
  }
}

// Each component's 1 σ ellipse in (input, coordinate): the 2 x 2 block of its covariance (the
// marginal of a Gaussian on a product of R^n is its block), or without an input a bar of mean
// ± 1 σ right of the data.
void draw_models(Canvas& canvas, const Chart& c, const Drawn& d) {
  const int axis = d.layout.axis;
  std::size_t bar = 0, bars = 0;
  for (const DrawnModel& model : d.models) bars += model.gmm.size();
  for (const DrawnModel& model : d.models)
    for (const Gaussian<Manifold>& g : model.gmm.components()) {
      const Eigen::MatrixXd& s = g.covariance();
      const double my = g.mean()[c.point];
      if (axis < 0) {
        const double x = c.x.to + 14.0 + (kStrip - 24.0) * (bars > 1 ? double(bar++) / double(bars - 1) : 0.5);
        canvas.line({{x, c.y(my - sd(s, c.tangent))}, {x, c.y(my + sd(s, c.tangent))}}, model.colour, 2.5f, kModels);
        canvas.marker(x, c.y(my), model.colour, 7.0f, render::MarkerShape::disc, kModels);
        continue;
      }
      const int ta = d.m.tangent_offset(axis);
      const double mx = g.mean()[d.m.point_offset(axis)], l11 = sd(s, ta);
      const double l21 = l11 > 0 ? s(c.tangent, ta) / l11 : 0.0, l22 = std::sqrt(std::max(s(c.tangent, c.tangent) - l21 * l21, 0.0));
      std::vector<Vec2> ellipse;
      for (int k = 0; k < 48; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 48, u = std::cos(a), v = std::sin(a);
        ellipse.emplace_back(c.x(mx + l11 * u), c.y(my + l21 * u + l22 * v));
      }
      canvas.line(ellipse, model.colour, 2.5f, kModels, false, true);
      canvas.marker(c.x(mx), c.y(my), model.colour, 7.0f, render::MarkerShape::disc, kModels);
    }
}

// One piece of the band: the parallelogram over [a.x, b.x] centred on the mean's segment a-b,
// half as tall as the band's average there (design pixels).
void band_piece(Canvas& canvas, const Vec2& a, const Vec2& b, double half_a, double half_b) {
  const Eigen::Vector3d wa = canvas.at(a.x(), a.y(), kBand), wb = canvas.at(b.x(), b.y(), kBand);
  render::TangentPlane p;
  p.center = figures::to_float(0.5 * (wa + wb));
  p.basis.col(0) = figures::to_float(0.5 * (wb - wa));
  p.basis.col(1) = Eigen::Vector3f(0.0f, 0.0f, static_cast<float>(0.5 * (half_a + half_b) / Canvas::kSize));
  p.half_size = 1.0f;
  p.fill = colours::band;
  p.border = render::rgba(0, 0, 0, 0);
  canvas.scene().tangent_planes.push_back(p);
}

void draw_track(Canvas& canvas, const Chart& c, const Track& t, int factor, bool band, const render::Color& colour,
                float width, Layer layer) {
  std::vector<Vec2> mean;
  std::vector<double> half;
  for (int s = 0; s < t.steps(); ++s) {
    mean.emplace_back(c.x(t.axis_values[static_cast<std::size_t>(s)]), c.y(t.joint(c.point, s)));
    half.push_back(t.is_output(factor) ? std::abs(c.y(t.joint(c.point, s) + 2.0 * sd(t.covariance(factor, s), c.coordinate)) - mean.back().y()) : 0.0);
  }
  if (band && t.is_output(factor))
    for (std::size_t s = 0; s + 1 < mean.size(); ++s) band_piece(canvas, mean[s], mean[s + 1], half[s], half[s + 1]);
  if (mean.size() > 1) {
    canvas.line(mean, colour, width, layer);
    return;
  }
  // One step (the explorer's conditioned point): a dashed line at its input, the mean, ±2 σ.
  const Vec2 p = mean.front();
  canvas.line({{p.x(), c.top}, {p.x(), c.bottom}}, colour, 1.5f, kGrid, true);
  canvas.line({{p.x(), p.y() - half.front()}, {p.x(), p.y() + half.front()}}, colour, 2.5f, layer);
  for (double y : {p.y() - half.front(), p.y() + half.front()}) canvas.line({{p.x() - 8, y}, {p.x() + 8, y}}, colour, 2.5f, layer);
  canvas.marker(p.x(), p.y(), colour, 12.0f, render::MarkerShape::disc, layer);
}

std::vector<std::string> chart_notes(const Drawn& d, int dim) {
  std::vector<std::string> notes;
  if (const std::string n = data_note(d); !n.empty()) notes.push_back(n);
  notes.push_back(models_note(d) + (d.layout.axis >= 0 ? ", each a 1 σ ellipse of (" + d.axis_name + ", coordinate)"
                                                        : ", each mean ± 1 σ at the right"));
  if (d.reproduction) notes.push_back(reproduction_note(d) + ", shaded ± 2 σ");
  if (d.conditioned) notes.push_back(conditioned_note(d));
  if (dim > kMaxCoordinates)
    notes.push_back("coordinates " + std::to_string(kMaxCoordinates + 1) + "–" + std::to_string(dim) +
                    " are not drawn (their numbers are in the figure's JSON)");
  return notes;
}

}  // namespace

BuiltPanel chart_panel(const Drawn& d, const PanelPlan& plan) {
  Canvas canvas;
  const int f = plan.factor, dim = d.m.factor(f).dim(), shown = std::min(dim, kMaxCoordinates);
  style::add_heading(canvas.scene(), d.heading(f));
  const double notes_top = style::add_notes(canvas.scene(), chart_notes(d, dim));
  const double top = style::kTitleBottom + style::kHeadingPitch + 12.0, bottom = notes_top - kBottomBand;
  const double height = (bottom - top) / shown;
  const Scale x = x_range(d).scale(kLeft, d.layout.axis >= 0 ? kRight : kRight - kStrip);
  json::Value charts = json::Value::Array{};
  for (int i = 0; i < shown; ++i) {
    Chart c{i, d.m.point_offset(f) + i, d.m.tangent_offset(f) + i, x, {}, top + i * height + kNameBand, top + (i + 1) * height - kGap};
    c.y = y_range(d, f, c).scale(c.bottom, c.top);
    const std::string& name = d.columns[static_cast<std::size_t>(c.point)];
    canvas.text(name, kLeft, c.top - 6, kNameSize, style::kInk, 0.0, 1.0);
    draw_grid(canvas, c, i + 1 == shown, d.axis_name);
    draw_data(canvas, c, d);
    draw_models(canvas, c, d);
    if (d.reproduction) draw_track(canvas, c, *d.reproduction, f, true, colours::reproduction, 3.5f, kMean);
    if (d.conditioned) draw_track(canvas, c, *d.conditioned, f, false, colours::conditioned, 3.0f, kConditioned);
    json::Value v;
    v.set("coordinate", name);
    v.set("y_range", json::Value::Array{c.y.low, c.y.high});
    v.set("y_pixels", json::Value::Array{c.y.from, c.y.to});
    charts.push_back(std::move(v));
  }
  json::Value n;
  n.set("factor", f);
  n.set("kind", "chart");
  n.set("heading", d.heading(f));
  n.set("axis", d.axis_name);
  n.set("x_range", json::Value::Array{x.low, x.high});
  n.set("x_pixels", json::Value::Array{x.from, x.to});
  n.set("charts", std::move(charts));
  n.set("coordinates_drawn", shown);
  return {canvas.take(), std::move(n)};
}

}  // namespace riemlab::show
