// Fixed-seed S^2 data shared by the engine benchmarks and the kernel floor, so both time the same
// points.
#pragma once

#include <cstddef>
#include <random>
#include <vector>

#include "engine/typed/gaussian.hpp"
#include "engine/manifold/sphere2.hpp"

namespace riemlab::bench {

inline constexpr std::size_t kManyPoints = 100'000;
inline constexpr unsigned kSeed = 20170101;

// Uniformly distributed points of S^2 (normalised standard normal vectors).
inline std::vector<Sphere2::Point> uniform_points(std::size_t n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::vector<Sphere2::Point> points(n);
  for (Sphere2::Point& p : points) {
    do p = Sphere2::Point(normal(rng), normal(rng), normal(rng));
    while (p.norm() < 1e-3);
    p.normalize();
  }
  return points;
}

// Standard normal tangent vectors: |v| up to ~4 rad, beyond the antipode too.
inline std::vector<Sphere2::Tangent> normal_tangents(std::size_t n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Sphere2::Tangent> v(n);
  for (Sphere2::Tangent& t : v) t = Sphere2::Tangent(normal(rng), normal(rng));
  return v;
}

// A generic Gaussian on S^2: mean away from the poles, correlated, about 0.3 rad wide.
inline Gaussian<Sphere2> test_gaussian() {
  Eigen::Matrix2d sigma;
  sigma << 0.09, 0.024, 0.024, 0.04;
  return {Sphere2::Point(0.3, -0.5, 0.8).normalized(), sigma};
}

// The base point of the Log and Exp benchmarks.
inline Sphere2::Point test_base_point() { return Sphere2::Point(-0.6, 0.2, 0.5).normalized(); }

}  // namespace riemlab::bench
