#include "scenes/chart_json.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

#include "scenes/json_fields.hpp"

namespace riemlab::scenes {

namespace {

// Data values: anything a float holds well (render::kMaxRangeMagnitude); what lies outside the
// axes' ranges is clipped when drawn.
float value(const json::Value& v) {
  return static_cast<float>(read_number_in(v, -render::kMaxRangeMagnitude, render::kMaxRangeMagnitude));
}

Eigen::Vector2f range(const json::Value& v) { return read_range(v).cast<float>(); }

std::vector<render::ChartLine> read_lines(const json::Value& v) {
  std::vector<render::ChartLine> out;
  long long points = 0;
  for (const auto& l : v.as_array()) {
    check_members(l, {"points", "color", "width"});
    render::ChartLine line;
    points += static_cast<long long>(l["points"].as_array().size());
    if (points > render::kMaxChartPoints) {
      fail(l["points"], "the chart's lines reach " + std::to_string(points) + " points, at most " +
                            std::to_string(render::kMaxChartPoints));
    }
    line.points.reserve(l["points"].as_array().size());
    for (const auto& p : l["points"].as_array()) {
      p.numbers(2);  // two numbers, or an error saying so
      line.points.emplace_back(value(p.at(0)), value(p.at(1)));
    }
    if (const auto* x = l.find("color")) line.color = read_color(*x);
    if (const auto* x = l.find("width")) {
      line.width = static_cast<float>(read_positive_at_most(*x, render::kMaxPixelSize));
    }
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<render::ChartBox> read_boxes(const json::Value& v) {
  std::vector<render::ChartBox> out;
  std::size_t outliers = 0;
  for (const auto& b : read_array(v, render::kMaxChartBoxes)) {
    check_members(b, {"x", "half_width", "whisker_low", "q1", "median", "q3", "whisker_high",
                      "outliers", "fill"});
    render::ChartBox box;
    box.x = value(b["x"]);
    if (const auto* h = b.find("half_width")) box.half_width = value(*h);
    box.whisker_low = value(b["whisker_low"]);
    box.q1 = value(b["q1"]);
    box.median = value(b["median"]);
    box.q3 = value(b["q3"]);
    box.whisker_high = value(b["whisker_high"]);
    if (!(box.whisker_low <= box.q1 && box.q1 <= box.median && box.median <= box.q3 &&
          box.q3 <= box.whisker_high)) {
      fail(b, "expected whisker_low <= q1 <= median <= q3 <= whisker_high");
    }
    if (const auto* o = b.find("outliers")) {
      outliers += o->as_array().size();
      if (outliers > static_cast<std::size_t>(render::kMaxChartOutliers)) {
        fail(*o, "the chart's boxes reach " + std::to_string(outliers) + " outliers, at most " +
                     std::to_string(render::kMaxChartOutliers));
      }
      for (const auto& x : o->as_array()) box.outliers.push_back(value(x));
    }
    if (const auto* f = b.find("fill")) box.fill = read_color(*f);
    out.push_back(std::move(box));
  }
  return out;
}

std::vector<std::string> read_texts(const json::Value& v, int at_most) {
  std::vector<std::string> out;
  for (const auto& s : read_array(v, at_most)) out.push_back(read_text(s));
  return out;
}

render::ChartMatrix read_matrix(const json::Value& v) {
  check_members(v, {"values", "colormap", "range", "row_labels", "col_labels", "show_values", "value_decimals"});
  render::ChartMatrix m;
  const json::Value& values = v["values"];
  for (const auto& row : read_array(values, render::kMaxMatrixSide)) read_array(row, render::kMaxMatrixSide);
  const auto rows = values.matrix();
  m.rows = static_cast<int>(rows.size());
  m.cols = rows.empty() ? 0 : static_cast<int>(rows[0].size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t k = 0; k < rows[r].size(); ++k) m.values.push_back(value(values.at(r).at(k)));
  if (const auto* x = v.find("colormap")) {
    constexpr render::Colormap kMaps[] = {render::Colormap::paper, render::Colormap::viridis,
                                          render::Colormap::diverging};
    m.colormap = kMaps[read_choice(*x, {"paper", "viridis", "diverging"})];
  }
  if (const auto* x = v.find("range")) {
    const Eigen::Vector2f r = range(*x);
    m.low = r[0];
    m.high = r[1];
  }
  if (const auto* x = v.find("row_labels")) m.row_labels = read_texts(*x, render::kMaxMatrixSide);
  if (const auto* x = v.find("col_labels")) m.col_labels = read_texts(*x, render::kMaxMatrixSide);
  m.show_values = v.bool_or("show_values", false);
  if (const auto* x = v.find("value_decimals")) m.value_decimals = read_integer_in(*x, -1, render::kMaxValueDecimals);
  return m;
}

}  // namespace

render::Chart chart_from_json(const json::Value& c) {
  check_members(c, {"origin", "size", "title", "x_label", "y_label", "x_range", "y_range",
                    "x_ticks", "y_ticks", "x_tick_labels", "x_grid", "x_axis_ticks", "lines",
                    "boxes", "matrix", "font_size", "background"});
  render::Chart out;
  if (const auto* v = c.find("origin")) out.origin = read_pixel(*v).cast<float>();
  if (const auto* v = c.find("size")) {
    out.size = read_pixel(*v).cast<float>();
    if (!(out.size.x() > 0.0f && out.size.y() > 0.0f)) fail(*v, "expected a positive [width, height]");
  }
  if (const auto* v = c.find("title")) out.title = read_text(*v);
  if (const auto* v = c.find("x_label")) out.x_label = read_text(*v);
  if (const auto* v = c.find("y_label")) out.y_label = read_text(*v);
  if (const auto* v = c.find("x_range")) out.x_range = range(*v);
  if (const auto* v = c.find("y_range")) out.y_range = range(*v);
  if (const auto* v = c.find("x_ticks")) out.x_ticks = read_integer_in(*v, 0, render::kMaxChartTicks);
  if (const auto* v = c.find("y_ticks")) out.y_ticks = read_integer_in(*v, 0, render::kMaxChartTicks);
  if (const auto* v = c.find("x_tick_labels")) out.x_tick_labels = read_texts(*v, render::kMaxChartCategories);
  out.x_grid = c.bool_or("x_grid", false);
  out.x_axis_ticks = c.bool_or("x_axis_ticks", true);
  if (const auto* v = c.find("font_size")) {
    out.font_size = static_cast<float>(read_positive_at_most(*v, render::kMaxFontSize));
  }
  if (const auto* v = c.find("background")) out.background = read_color(*v);
  if (const auto* v = c.find("lines")) out.lines = read_lines(*v);
  if (const auto* v = c.find("boxes")) out.boxes = read_boxes(*v);
  if (const auto* v = c.find("matrix")) out.matrix = read_matrix(*v);
  return out;
}

}  // namespace riemlab::scenes
