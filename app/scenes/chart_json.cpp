#include "app/scenes/chart_json.hpp"

#include <Eigen/Core>

#include "app/scenes/json_fields.hpp"

namespace riemlab::scenes {

render::Chart chart_from_json(const json::Value& c) {
  check_members(c, {"origin", "size", "title", "x_label", "y_label", "x_range", "y_range",
                    "x_ticks", "y_ticks", "x_tick_labels", "lines", "boxes", "matrix",
                    "font_size", "background"});
  render::Chart out;
  if (const auto* v = c.find("origin")) out.origin = read_vec2(*v).cast<float>();
  if (const auto* v = c.find("size")) out.size = read_vec2(*v).cast<float>();
  out.title = c.string_or("title", "");
  out.x_label = c.string_or("x_label", "");
  out.y_label = c.string_or("y_label", "");
  const auto range = [](const json::Value& v) {
    const Eigen::Vector2d r = read_vec2(v);
    if (!(r[1] > r[0])) fail(v, "expected [low, high] with low < high");
    return Eigen::Vector2f(r.cast<float>());
  };
  if (const auto* v = c.find("x_range")) out.x_range = range(*v);
  if (const auto* v = c.find("y_range")) out.y_range = range(*v);
  if (const auto* v = c.find("x_ticks")) out.x_ticks = v->integer();
  if (const auto* v = c.find("y_ticks")) out.y_ticks = v->integer();
  if (const auto* v = c.find("x_tick_labels")) {
    for (const auto& s : v->as_array()) out.x_tick_labels.push_back(s.string());
  }
  if (const auto* v = c.find("font_size")) out.font_size = static_cast<float>(read_positive(*v));
  if (const auto* v = c.find("background")) out.background = read_color(*v);
  if (const auto* v = c.find("lines")) {
    for (const auto& l : v->as_array()) {
      check_members(l, {"points", "color", "width"});
      render::ChartLine line;
      for (const auto& p : l["points"].as_array()) line.points.push_back(read_vec2(p).cast<float>());
      if (const auto* x = l.find("color")) line.color = read_color(*x);
      if (const auto* x = l.find("width")) line.width = static_cast<float>(read_positive(*x));
      out.lines.push_back(std::move(line));
    }
  }
  if (const auto* v = c.find("boxes")) {
    for (const auto& b : v->as_array()) {
      check_members(b, {"x", "half_width", "whisker_low", "q1", "median", "q3", "whisker_high",
                        "outliers", "fill"});
      render::ChartBox box;
      box.x = static_cast<float>(b["x"].number());
      box.half_width = static_cast<float>(b.number_or("half_width", 0.3));
      box.whisker_low = static_cast<float>(b["whisker_low"].number());
      box.q1 = static_cast<float>(b["q1"].number());
      box.median = static_cast<float>(b["median"].number());
      box.q3 = static_cast<float>(b["q3"].number());
      box.whisker_high = static_cast<float>(b["whisker_high"].number());
      if (!(box.whisker_low <= box.q1 && box.q1 <= box.median && box.median <= box.q3 &&
            box.q3 <= box.whisker_high)) {
        fail(b, "expected whisker_low <= q1 <= median <= q3 <= whisker_high");
      }
      if (const auto* o = b.find("outliers")) {
        for (double x : o->numbers()) box.outliers.push_back(static_cast<float>(x));
      }
      if (const auto* f = b.find("fill")) box.fill = read_color(*f);
      out.boxes.push_back(std::move(box));
    }
  }
  if (const auto* v = c.find("matrix")) {
    check_members(*v, {"values", "colormap", "range", "row_labels", "col_labels", "show_values"});
    render::ChartMatrix m;
    const auto rows = (*v)["values"].matrix();
    m.rows = static_cast<int>(rows.size());
    m.cols = rows.empty() ? 0 : static_cast<int>(rows[0].size());
    for (const auto& row : rows)
      for (double x : row) m.values.push_back(static_cast<float>(x));
    if (const auto* x = v->find("colormap")) {
      m.colormap = read_choice(*x, {"paper", "viridis"}) == 1 ? render::Colormap::viridis
                                                              : render::Colormap::paper;
    }
    if (const auto* x = v->find("range")) {
      const Eigen::Vector2f r = range(*x);
      m.low = r[0];
      m.high = r[1];
    }
    if (const auto* x = v->find("row_labels")) for (const auto& s : x->as_array()) m.row_labels.push_back(s.string());
    if (const auto* x = v->find("col_labels")) for (const auto& s : x->as_array()) m.col_labels.push_back(s.string());
    m.show_values = v->bool_or("show_values", false);
    out.matrix = std::move(m);
  }
  return out;
}

}  // namespace riemlab::scenes
