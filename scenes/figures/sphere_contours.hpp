// Contour lines of a scalar field on the unit sphere: marching squares on a latitude-longitude
// grid, crossings joined into polylines. Used by the figures (Fig. 3's contours of the true and
// the approximated log-likelihood) and by the explorer's display settings.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

namespace riemlab::figures {

// `count` levels evenly inside (low, high), excluding the ends.
std::vector<float> evenly_spaced_levels(float low, float high, int count);

// A scalar field sampled once on a latitude-longitude grid of the unit sphere: rows + 1 rings from
// the north pole (row 0) to the south pole, 2 * rows points each. Contours at any number of levels
// reuse the samples, so a figure that draws the same field's contours several times (Fig. 3: on
// both panels, and again to measure them) evaluates the field once.
class SphereGrid {
 public:
  SphereGrid(const std::function<float(const Eigen::Vector3f&)>& f, int rows = 90);
  // The field's values at points(rows), in that order (from a batch evaluation).
  SphereGrid(int rows, std::vector<float> values);

  // The grid's points, ring by ring from the north pole, 2 * rows per ring.
  static std::vector<Eigen::Vector3f> points(int rows);

  // The polylines where f(x) = level, for each level, in the order of `levels`.
  std::vector<std::vector<Eigen::Vector3f>> contours(const std::vector<float>& levels) const;

  int rows() const { return rows_; }

 private:
  static Eigen::Vector3f point(int rows, int i, int j);
  Eigen::Vector3f point(int i, int j) const { return point(rows_, i, j); }
  float at(int i, int j) const { return value_[static_cast<std::size_t>(i) * cols_ + (j % cols_)]; }
  void add_contours(float level, std::vector<std::vector<Eigen::Vector3f>>& lines) const;
  void find_ring_ranges();

  int rows_;
  int cols_;
  std::vector<float> value_;
  // The smallest and largest value of each ring (-inf and +inf for a ring holding a NaN): a row
  // of cells between two rings that both lie above, or both at or below, a level has no crossing.
  std::vector<float> ring_low_, ring_high_;
};

// The polylines where f(x) = level, for each level, on a `rows` x `2 * rows` grid:
// SphereGrid(f, rows).contours(levels).
std::vector<std::vector<Eigen::Vector3f>> sphere_contours(
    const std::function<float(const Eigen::Vector3f&)>& f, const std::vector<float>& levels,
    int rows = 90);

}  // namespace riemlab::figures
