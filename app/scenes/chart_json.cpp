#include "app/scenes/chart_json.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

#include "app/scenes/json_fields.hpp"

namespace riemlab::scenes {

render::Chart chart_from_json(const json::Value& c) {
  check_members(c, {"origin", "size", "title", "x_label", "y_label", "x_range", "y_range",
                    "x_ticks", "y_ticks", "x_tick_labels", "lines", "boxes", "matrix",
                    "font_size", "background"});
  render::Chart out;
  if (const auto* v = c.find("origin")) out.origin = read_pixel(*v).cast<float>();
  if (const auto* v = c.find("size")) {
    out.size = read_pixel(*v).cast<float>();
    if (!(out.size.x() > 0.0f && out.size.y() > 0.0f)) fail(*v, "expected a positive [width, height]");
  }
  if (const auto* v = c.find("title")) out.title = read_text(*v);
  if (const auto* v = c.find("x_label")) out.x_label = read_text(*v);
  if (const auto* v = c.find("y_label")) out.y_label = read_text(*v);
  const auto range = [](const json::Value& v) { return Eigen::Vector2f(read_range(v).cast<float>()); };
  if (const auto* v = c.find("x_range")) out.x_range = range(*v);
  if (const auto* v = c.find("y_range")) out.y_range = range(*v);
  if (const auto* v = c.find("x_ticks")) out.x_ticks = read_integer_in(*v, 0, render::kMaxChartTicks);
  if (const auto* v = c.find("y_ticks")) out.y_ticks = read_integer_in(*v, 0, render::kMaxChartTicks);
  if (const auto* v = c.find("x_tick_labels")) {
    for (const auto& s : read_array(*v, render::kMaxChartCategories)) {
      out.x_tick_labels.push_back(read_text(s));
    }
  }
  if (const auto* v = c.find("font_size")) {
    out.font_size = static_cast<float>(read_positive_at_most(*v, render::kMaxFontSize));
  }
  if (const auto* v = c.find("background")) out.background = read_color(*v);
  // Data values: anything a float holds well (render::kMaxRangeMagnitude); what lies outside the
  // axes' ranges is clipped when drawn.
  const auto value = [](const json::Value& v) {
    return static_cast<float>(read_number_in(v, -render::kMaxRangeMagnitude, render::kMaxRangeMagnitude));
  };
  if (const auto* v = c.find("lines")) {
    long long points = 0;
    for (const auto& l : v->as_array()) {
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
      out.lines.push_back(std::move(line));
    }
  }
  if (const auto* v = c.find("boxes")) {
    std::size_t outliers = 0;
    for (const auto& b : read_array(*v, render::kMaxChartBoxes)) {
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
      out.boxes.push_back(std::move(box));
    }
  }
  if (const auto* v = c.find("matrix")) {
    check_members(*v, {"values", "colormap", "range", "row_labels", "col_labels", "show_values"});
    render::ChartMatrix m;
    const json::Value& values = (*v)["values"];
    for (const auto& row : read_array(values, render::kMaxMatrixSide)) read_array(row, render::kMaxMatrixSide);
    const auto rows = values.matrix();
    m.rows = static_cast<int>(rows.size());
    m.cols = rows.empty() ? 0 : static_cast<int>(rows[0].size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t k = 0; k < rows[r].size(); ++k) m.values.push_back(value(values.at(r).at(k)));
    if (const auto* x = v->find("colormap")) {
      m.colormap = read_choice(*x, {"paper", "viridis"}) == 1 ? render::Colormap::viridis
                                                              : render::Colormap::paper;
    }
    if (const auto* x = v->find("range")) {
      const Eigen::Vector2f r = range(*x);
      m.low = r[0];
      m.high = r[1];
    }
    if (const auto* x = v->find("row_labels")) {
      for (const auto& s : read_array(*x, render::kMaxMatrixSide)) m.row_labels.push_back(read_text(s));
    }
    if (const auto* x = v->find("col_labels")) {
      for (const auto& s : read_array(*x, render::kMaxMatrixSide)) m.col_labels.push_back(read_text(s));
    }
    m.show_values = v->bool_or("show_values", false);
    out.matrix = std::move(m);
  }
  return out;
}

}  // namespace riemlab::scenes
