// Sec. IV's claims about the bimanual data, held on the bundled data set (the generator's output):
// the cross-validation's far outliers are the splits whose validation locations are absent from
// training, at several times the median (Fig. 7); the left hand, held level, has rotations about
// x2 and x3 that correlate with nothing outside its own orientation (Fig. 8b).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "engine/bimanual/crossval.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/bimanual/pose_model.hpp"
#include "engine/bimanual/pouring_csv.hpp"
#include "engine/bimanual/pouring_generator.hpp"

using namespace riemlab;
using namespace riemlab::bimanual;

namespace {

const CrossvalResult& bundled_crossval() {
  static const CrossvalResult result = [] {
    CrossvalOptions options;
    options.threads = 2;
    return run_crossval(read_pouring_csv(bundled_pouring_csv_path()), options);
  }();
  return result;
}

// The largest |rho| between the left hand's omega_2, omega_3 (rows 4, 5) and every coordinate
// outside the left orientation's block (3..5).
double left_level_correlation(const std::vector<Demonstration>& demos) {
  const PoseModelSummary s = summarize_pose_model(fit_pose_model(demos).gaussian);
  double largest = 0.0;
  for (int r : {4, 5})
    for (int c = 0; c < 12; ++c)
      if (c < 3 || c > 5) largest = std::max(largest, std::abs(s.correlation(r, c)));
  return largest;
}

}  // namespace

TEST_CASE("Fig. 7: the far outliers are the splits whose validation locations are absent from training, "
          "at several times the median", "[bimanual][crossval][claims]") {
  const CrossvalResult& r = bundled_crossval();
  const BoxStatistics& box = r.box;
  REQUIRE(r.splits.size() == 495);
  // The paper: a median of about 0.15 rad.
  CHECK(box.median > 0.10);
  CHECK(box.median < 0.20);
  // Every far outlier (beyond Q3 + 3 IQR) is such a split, and there are several.
  std::vector<double> far;
  for (const BoxStatistics::Outlier& o : box.outliers) {
    if (!o.far) continue;
    INFO("split " << o.index << " error " << o.value);
    CHECK(r.splits[o.index].disjoint_locations);
    far.push_back(o.value);
  }
  CHECK(far.size() >= 3);
  // The three largest errors are disjoint splits at 3 times the median or more (the paper's far
  // outliers: 0.5-0.8 rad at a median of 0.15).
  std::vector<const SplitResult*> sorted;
  for (const SplitResult& s : r.splits) sorted.push_back(&s);
  std::sort(sorted.begin(), sorted.end(), [](const SplitResult* a, const SplitResult* b) { return a->error > b->error; });
  for (int k = 0; k < 3; ++k) {
    INFO("rank " << k << ": error " << sorted[k]->error);
    CHECK(sorted[k]->disjoint_locations);
    CHECK(sorted[k]->error >= 3.0 * box.median);
  }
  // No split whose validation locations were seen in training is a far outlier.
  const double fence = box.upper_quartile + 3.0 * box.interquartile_range();
  for (const SplitResult& s : r.splits)
    if (!s.disjoint_locations) CHECK(s.error < fence);
}

TEST_CASE("Fig. 7: the largest errors are the splits that leave a whole lateral column of the workspace "
          "to validation", "[bimanual][crossval][claims]") {
  // The workspace's columns are its lateral positions (locations k = 3 row + column): a Gaussian
  // fitted to two columns extrapolates the curved dependence on the lateral position linearly.
  const CrossvalResult& r = bundled_crossval();
  std::vector<const SplitResult*> sorted;
  for (const SplitResult& s : r.splits) sorted.push_back(&s);
  std::sort(sorted.begin(), sorted.end(), [](const SplitResult* a, const SplitResult* b) { return a->error > b->error; });
  const auto location_of = [&](int id) {
    for (std::size_t i = 0; i < r.demonstration_ids.size(); ++i)
      if (r.demonstration_ids[i] == id) return r.demonstration_locations[i];
    FAIL("no demonstration " << id);
    return -1;
  };
  for (int k = 0; k < 3; ++k) {
    std::set<int> columns, locations;
    for (int id : sorted[k]->validation_ids) {
      locations.insert(location_of(id));
      columns.insert(location_of(id) % 3);
    }
    INFO("rank " << k);
    CHECK(locations.size() == 2);
    CHECK(columns.size() == 1);
  }
}

TEST_CASE("Fig. 8b: the left hand held level, its omega_2, omega_3 correlate with nothing outside omega_L",
          "[bimanual][claims]") {
  CHECK(left_level_correlation(read_pouring_csv(bundled_pouring_csv_path())) <= 0.25);
  // Not a lucky seed: the generator's model has it.
  for (std::uint64_t seed : {1, 2, 3}) {
    PouringGeneratorOptions options;
    options.seed = seed;
    INFO("seed " << seed);
    CHECK(left_level_correlation(generate_pouring_demonstrations(options)) <= 0.25);
  }
  // While the left yaw (omega_1) is strongly correlated with the right orientation (Sec. IV).
  const PoseModelSummary s =
      summarize_pose_model(fit_pose_model(read_pouring_csv(bundled_pouring_csv_path())).gaussian);
  CHECK(s.correlation.block<3, 1>(9, 3).cwiseAbs().maxCoeff() > 0.3);
}

TEST_CASE("a demonstration at a new location, from the generator's model", "[bimanual][generator]") {
  const Eigen::Vector3d centre(0.92, -0.30, 0.10);
  const Demonstration a = generate_pouring_demonstration_at(centre, 6, 1000, -1);
  const Demonstration b = generate_pouring_demonstration_at(centre, 6, 1000, -1);
  const Demonstration c = generate_pouring_demonstration_at(centre, 7, 1000, -1);
  REQUIRE(a.poses.size() == 100);
  CHECK(a.id == 1000);
  CHECK(a.location == -1);
  CHECK(a.poses == b.poses);
  CHECK(a.poses != c.poses);
  // The hands pour there: their midpoint at the pour is near the centre.
  const Pose& mid = a.poses[50];
  const Eigen::Vector3d between = 0.5 * (left_position(mid) + right_position(mid));
  CHECK((between.head<2>() - centre.head<2>()).norm() < 0.03);
  CHECK_THROWS_AS(generate_pouring_demonstration_at(Eigen::Vector3d(0.8, std::nan(""), 0.1), 1), Error);
}
