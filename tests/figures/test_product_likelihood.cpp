// Fig. 3's true log-likelihood (eq. 12) at its samples: the kept per-Gaussian terms
// (scenes/figures/product_likelihood.hpp) give bit for bit the values evaluated afresh, whichever
// of the Gaussians moved since the last call; and the contours' departures from the
// approximation's ellipses (product_figure.hpp) equal a search of the whole ellipse.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <vector>

#include "engine/typed/gaussian.hpp"
#include "scenes/figures/product_figure.hpp"
#include "scenes/figures/product_likelihood.hpp"

using namespace riemlab;
using figures::detail::sample_points;
using figures::detail::true_log_likelihood_at_samples;
using figures::detail::true_log_likelihood_many;

namespace {

Gaussian<S2> gaussian(const Eigen::Vector3d& mean, double s1, double s2, double c) {
  Eigen::Matrix2d cov;
  cov << s1, c, c, s2;
  return Gaussian<S2>(mean.normalized(), cov);
}

void check_same(const std::vector<Gaussian<S2>>& gs) {
  const std::vector<double> kept = true_log_likelihood_at_samples(gs);
  const std::vector<double> fresh = true_log_likelihood_many(gs, sample_points());
  REQUIRE(kept.size() == fresh.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < kept.size(); ++i) differing += kept[i] != fresh[i];
  CHECK(differing == 0);
}

}  // namespace

TEST_CASE("Fig. 3's kept terms equal a fresh evaluation, whichever Gaussian moved", "[figures]") {
  const Gaussian<S2> a = gaussian({0.3, 0.1, 0.95}, 0.05, 0.02, 0.01);
  const Gaussian<S2> b = gaussian({-0.2, 0.4, 0.89}, 0.03, 0.06, -0.01);
  const Gaussian<S2> moved = gaussian({-0.25, 0.42, 0.87}, 0.03, 0.06, -0.01);
  const Gaussian<S2> widened = gaussian({-0.2, 0.4, 0.89}, 0.03, 0.07, -0.01);  // b's mean
  const Gaussian<S2> c = gaussian({0.0, -0.6, 0.8}, 0.08, 0.04, 0.0);
  check_same({a, b});         // both evaluated
  check_same({a, moved});     // a kept, the moved one evaluated
  check_same({a, b});         // both kept
  check_same({a, widened});   // a covariance edited, its mean kept
  check_same({b, a});         // the same terms summed in the other order
  check_same({a, b, c, moved, gaussian({1, 0, 0}, 0.1, 0.1, 0), gaussian({0, 1, 0}, 0.1, 0.2, 0),
              gaussian({0, 0, -1}, 0.2, 0.1, 0.05)});  // more than are kept
  // The values are eq. (12): the sum of the Gaussians' log densities.
  const std::vector<double> sum = true_log_likelihood_at_samples({a, b});
  const Eigen::Vector3d x = sample_points()[123];
  CHECK(sum[123] == Approx(a.log_density(x) + b.log_density(x)).epsilon(1e-12));
}

TEST_CASE("Fig. 3's contour departures equal a search of the whole ellipse at every point", "[figures]") {
  using figures::detail::ProductParameters;
  // fig3a's Gaussians, then moved about as a drag moves them, and a narrow pair far apart.
  const std::vector<std::array<double, 6>> cases = {
      {0.3, 0.1, 0.95, -0.2, 0.4, 0.89}, {0.35, 0.05, 0.93, -0.25, 0.42, 0.87},
      {0.5, -0.2, 0.84, -0.3, 0.1, 0.95}, {0.9, 0.0, 0.44, -0.4, 0.2, 0.89}};
  for (const auto& c : cases) {
    ProductParameters p;
    p.means = {Eigen::Vector3d(c[0], c[1], c[2]).normalized(), Eigen::Vector3d(c[3], c[4], c[5]).normalized()};
    p.covariances = {(Eigen::Matrix2d() << 0.05, 0.01, 0.01, 0.02).finished(),
                     (Eigen::Matrix2d() << 0.03, -0.01, -0.01, 0.06).finished()};
    const figures::detail::ProductFigure f = figures::detail::compute_product_figure(p);
    const json::Value departures = figures::detail::contour_departures(f);
    REQUIRE(departures.size() == f.sigma_levels.size());
    REQUIRE(!f.sigma_levels.empty());
    for (std::size_t i = 0; i < f.sigma_levels.size(); ++i) {
      const std::vector<Eigen::Vector3f> samples = figures::sphere_ellipse(f.product.gaussian, f.sigma_levels[i], 720);
      double largest = 0.0;
      for (const auto& line : f.sigma_contours[i])
        for (const Eigen::Vector3f& x : line) {
          const Eigen::Vector3d q = x.cast<double>().normalized();
          if (S2::distance(q, f.product.gaussian.mean()) > 2.0) continue;
          double best = -2.0;
          Eigen::Vector3d nearest = Eigen::Vector3d::Zero();
          for (const Eigen::Vector3f& e : samples) {
            const Eigen::Vector3d u = e.cast<double>().normalized();
            if (q.dot(u) > best) {
              best = q.dot(u);
              nearest = u;
            }
          }
          largest = std::max(largest, S2::distance(q, nearest));
        }
      INFO("level " << i);
      // (to rounding: the figure takes the dot products as one matrix product)
      CHECK(departures.at(i)["largest_distance_rad"].as_number() == Approx(largest).margin(1e-12));
    }
  }
}
