// A 2-D chart of a scene file (render::Chart: axes, lines, boxplots, a matrix of values) from its
// JSON; docs/scene-format.md lists the members:
//   {"origin": [x, y], "size": [w, h], "title": ..., "x_range": [lo, hi], "lines": [...],
//    "boxes": [{"x", "whisker_low", "q1", "median", "q3", "whisker_high", "outliers"}, ...],
//    "matrix": {"values": [[...]], "colormap": "paper", "range": [lo, hi], ...}}
#pragma once

#include "engine/io/json.hpp"
#include "render/scene.hpp"

namespace riemlab::scenes {

// Throws SceneFileError naming the member for a wrong type, an unknown member, an empty range
// (low >= high) or a box whose statistics are out of order.
render::Chart chart_from_json(const json::Value& value);

}  // namespace riemlab::scenes
