// A chart from its JSON (chart_json.hpp): read by walking render::Chart's field list
// (field_reader.hpp), so that a chart's field, once listed in render/scene_fields.hpp, is read
// from files too. Read here by hand: what a file writes in another shape than the struct (the
// ranges, checked drawable; the matrix's rows and its range) and the limits over all of a chart's
// lines and boxes, checked before any is read.
#include "scenes/chart_json.hpp"

#include <climits>
#include <string>

#include "scenes/field_reader.hpp"
#include "scenes/json_fields.hpp"

namespace riemlab::scenes {
namespace {

Eigen::Vector2f range(const json::Value& v) { return read_range(v).cast<float>(); }

// The number of elements of `member` over the objects of `list`, checked against `limit`
// before any of them is read.
void check_total(const json::Value& list, const char* member, long long limit, const char* what) {
  long long total = 0;
  for (const json::Value& item : read_array(list, LLONG_MAX)) {
    const json::Value* v = item.is_object() ? item.find(member) : nullptr;
    if (v == nullptr || !v->is_array()) continue;  // (reported when the item is read)
    total += static_cast<long long>(v->as_array().size());
    if (total > limit) {
      fail(*v, std::string("the chart's ") + what + " reach " + std::to_string(total) + " " + member +
                   ", at most " + std::to_string(limit));
    }
  }
}

std::vector<render::ChartBox> read_boxes(const json::Value& v) {
  check_total(v, "outliers", render::kMaxChartOutliers, "boxes");
  std::vector<render::ChartBox> out;
  for (const json::Value& b : read_array(v, render::kMaxChartBoxes)) {
    render::ChartBox& box = out.emplace_back();
    read_fields(b, box, {.required = {"x", "whisker_low", "q1", "median", "q3", "whisker_high"}});
    if (!(box.whisker_low <= box.q1 && box.q1 <= box.median && box.median <= box.q3 &&
          box.q3 <= box.whisker_high)) {
      fail(b, "expected whisker_low <= q1 <= median <= q3 <= whisker_high");
    }
  }
  return out;
}

// "values" as rows (rows and cols from their shape), "range" as [low, high]; the rest walked.
render::ChartMatrix read_matrix(const json::Value& v) {
  render::ChartMatrix m;
  read_fields(v, m, {.by_hand = {"values", "range"}, .not_read = {"rows", "cols", "low", "high"}});
  const json::Value& values = v["values"];
  for (const auto& row : read_array(values, render::kMaxMatrixSide)) read_array(row, render::kMaxMatrixSide);
  const auto rows = values.matrix();
  m.rows = static_cast<int>(rows.size());
  m.cols = rows.empty() ? 0 : static_cast<int>(rows[0].size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t k = 0; k < rows[r].size(); ++k)
      m.values.push_back(static_cast<float>(field_reader::number(values.at(r).at(k), render::kChartValue)));
  if (const auto* x = v.find("range")) {
    const Eigen::Vector2f r = range(*x);
    m.low = r[0];
    m.high = r[1];
  }
  return m;
}

}  // namespace

render::Chart chart_from_json(const json::Value& c) {
  render::Chart out;
  read_fields(c, out, {.by_hand = {"x_range", "y_range", "lines", "boxes", "matrix"}});
  if (!(out.size.x() > 0.0f && out.size.y() > 0.0f)) fail(c["size"], "expected a positive [width, height]");
  if (const auto* v = c.find("x_range")) out.x_range = range(*v);
  if (const auto* v = c.find("y_range")) out.y_range = range(*v);
  if (const auto* v = c.find("lines")) {
    check_total(*v, "points", render::kMaxChartPoints, "lines");
    field_reader::read_value(*v, out.lines, render::kFree);
  }
  if (const auto* v = c.find("boxes")) out.boxes = read_boxes(*v);
  if (const auto* v = c.find("matrix")) out.matrix = read_matrix(*v);
  return out;
}

}  // namespace riemlab::scenes
