#include "scenes/figures/sphere_contours.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace riemlab::figures {

std::vector<float> evenly_spaced_levels(float low, float high, int count) {
  std::vector<float> levels;
  for (int k = 1; k <= count; ++k) levels.push_back(low + (high - low) * k / (count + 1.0f));
  return levels;
}

SphereGrid::SphereGrid(const std::function<float(const Eigen::Vector3f&)>& f, int rows)
    : rows_(rows), cols_(2 * rows), value_(static_cast<std::size_t>(rows + 1) * 2 * rows) {
  for (int i = 0; i <= rows_; ++i)
    for (int j = 0; j < cols_; ++j) value_[static_cast<std::size_t>(i) * cols_ + j] = f(point(i, j));
  find_ring_ranges();
}

SphereGrid::SphereGrid(int rows, std::vector<float> values)
    : rows_(rows), cols_(2 * rows), value_(std::move(values)) {
  if (value_.size() != static_cast<std::size_t>(rows + 1) * cols_)
    throw std::invalid_argument("SphereGrid: " + std::to_string(value_.size()) + " values for a grid of " +
                                std::to_string((rows + 1) * cols_) + " points");
  find_ring_ranges();
}

void SphereGrid::find_ring_ranges() {
  ring_low_.assign(static_cast<std::size_t>(rows_) + 1, std::numeric_limits<float>::infinity());
  ring_high_.assign(static_cast<std::size_t>(rows_) + 1, -std::numeric_limits<float>::infinity());
  for (int i = 0; i <= rows_; ++i) {
    float& low = ring_low_[static_cast<std::size_t>(i)];
    float& high = ring_high_[static_cast<std::size_t>(i)];
    for (int j = 0; j < cols_; ++j) {
      const float v = at(i, j);
      if (std::isnan(v)) {
        low = -std::numeric_limits<float>::infinity();
        high = std::numeric_limits<float>::infinity();
        break;
      }
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
}

std::vector<Eigen::Vector3f> SphereGrid::points(int rows) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(static_cast<std::size_t>(rows + 1) * 2 * rows);
  for (int i = 0; i <= rows; ++i)
    for (int j = 0; j < 2 * rows; ++j) out.push_back(point(rows, i, j));
  return out;
}

Eigen::Vector3f SphereGrid::point(int rows, int i, int j) {
  const double theta = std::numbers::pi * i / rows;  // from the north pole
  const double phi = 2.0 * std::numbers::pi * j / (2 * rows);
  return Eigen::Vector3f(static_cast<float>(std::sin(theta) * std::cos(phi)),
                         static_cast<float>(std::sin(theta) * std::sin(phi)),
                         static_cast<float>(std::cos(theta)));
}

std::vector<std::vector<Eigen::Vector3f>> SphereGrid::contours(const std::vector<float>& levels) const {
  std::vector<std::vector<Eigen::Vector3f>> lines;
  for (float level : levels) add_contours(level, lines);
  return lines;
}

std::vector<std::vector<Eigen::Vector3f>> sphere_contours(
    const std::function<float(const Eigen::Vector3f&)>& f, const std::vector<float>& levels,
    int rows) {
  return SphereGrid(f, rows).contours(levels);
}

void SphereGrid::add_contours(float level, std::vector<std::vector<Eigen::Vector3f>>& lines) const {
  const int rows = rows_, cols = cols_;
  // Edge ids: 2 * (i * cols + j) for the edge (i, j)-(i, j+1), + 1 for (i, j)-(i+1, j).
  std::unordered_map<std::int64_t, Eigen::Vector3f> crossing;
  std::unordered_map<std::int64_t, std::vector<std::int64_t>> links;
  const auto edge = [&](int i0, int j0, int i1, int j1) -> std::int64_t {
    const std::int64_t base = static_cast<std::int64_t>(i0) * cols + (j0 % cols);
    const std::int64_t id = 2 * base + (i1 == i0 ? 0 : 1);
    if (!crossing.count(id)) {
      const float a = at(i0, j0) - level, b = at(i1, j1) - level;
      const float t = a / (a - b);
      crossing[id] = ((1.0f - t) * point(i0, j0) + t * point(i1, j1 % cols)).normalized();
    }
    return id;
  };
  for (int i = 0; i < rows; ++i) {
    const std::size_t top = static_cast<std::size_t>(i), bottom = top + 1;
    if (std::min(ring_low_[top], ring_low_[bottom]) > level) continue;     // all above
    if (std::max(ring_high_[top], ring_high_[bottom]) <= level) continue;  // none above
    for (int j = 0; j < cols; ++j) {
      // Corners counter-clockwise: (i,j), (i,j+1), (i+1,j+1), (i+1,j); edges between them.
      const int ci[4] = {i, i, i + 1, i + 1};
      const int cj[4] = {j, j + 1, j + 1, j};
      bool above[4];
      for (int k = 0; k < 4; ++k) above[k] = at(ci[k], cj[k]) > level;
      std::int64_t cut[4];
      std::size_t cuts = 0;
      for (int k = 0; k < 4; ++k) {
        const int n = (k + 1) % 4;
        if (above[k] == above[n]) continue;
        // Canonical orientation: the lower (i, j) first.
        if (k == 0) cut[cuts++] = edge(i, j, i, j + 1);
        if (k == 1) cut[cuts++] = edge(i, j + 1, i + 1, j + 1);
        if (k == 2) cut[cuts++] = edge(i + 1, j, i + 1, j + 1);
        if (k == 3) cut[cuts++] = edge(i, j, i + 1, j);
      }
      // Two crossings: one segment; four (a saddle cell): pair them in order.
      for (std::size_t k = 0; k + 1 < cuts; k += 2) {
        links[cut[k]].push_back(cut[k + 1]);
        links[cut[k + 1]].push_back(cut[k]);
      }
    }
  }
  // Walk the chains: start from ends (one link) first, then the closed loops.
  std::unordered_map<std::int64_t, bool> used;
  const auto walk = [&](std::int64_t start) {
    std::vector<Eigen::Vector3f> line{crossing[start]};
    used[start] = true;
    std::int64_t current = start;
    for (;;) {
      std::int64_t next = -1;
      for (std::int64_t candidate : links[current]) {
        if (!used[candidate]) {
          next = candidate;
          break;
        }
      }
      if (next < 0) break;
      used[next] = true;
      line.push_back(crossing[next]);
      current = next;
    }
    // A closed loop ends next to its start: close it.
    if (line.size() > 2) {
      for (std::int64_t candidate : links[current]) {
        if (candidate == start) line.push_back(crossing[start]);
      }
    }
    if (line.size() >= 2) lines.push_back(std::move(line));
  };
  for (const auto& [id, neighbours] : links)
    if (neighbours.size() == 1 && !used[id]) walk(id);
  for (const auto& [id, neighbours] : links)
    if (!used[id]) walk(id);
}

}  // namespace riemlab::figures
