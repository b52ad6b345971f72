// Random inputs for property tests, generic over the Manifold concept: points, tangent vectors,
// symmetric positive definite matrices and Gaussians. Every generator takes the caller's engine, so
// that a test with a fixed seed (std::mt19937_64) sees the same cases on every run.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <random>
#include <type_traits>

#include "engine/typed/gaussian.hpp"
#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/static_manifold.hpp"
#include "engine/manifold/product.hpp"
#include "engine/manifold/sphere2.hpp"
#include "engine/manifold/sphere3.hpp"

namespace riemlab::test {

// ---- What kind of manifold a type is --------------------------------------------------------

template <class M>
struct IsEuclidean : std::false_type {};
template <int D>
struct IsEuclidean<Euclidean<D>> : std::true_type {};

template <class M>
struct IsProduct : std::false_type {};
template <class... Ms>
struct IsProduct<Product<Ms...>> : std::true_type {};

// The injectivity radius: Log_g is the inverse of Exp_g on the open ball of this radius.
//   R^d: infinite.  S^2: pi (the antipode is the cut locus).
//   S^3: pi/2, because the acos* logarithm identifies q with -q (|v| is half the rotation angle).
//   Product: the smallest of its factors'.
template <StaticManifold M>
constexpr double injectivity_radius() {
  if constexpr (IsEuclidean<M>::value) {
    return std::numeric_limits<double>::infinity();
  } else if constexpr (std::is_same_v<M, Sphere2>) {
    return std::numbers::pi;
  } else if constexpr (std::is_same_v<M, UnitQuaternion>) {
    return std::numbers::pi / 2.0;
  } else {
    static_assert(IsProduct<M>::value, "injectivity_radius: unknown manifold");
    double r = std::numeric_limits<double>::infinity();
    M::for_each_factor([&](auto i) {
      r = std::min(r, injectivity_radius<typename M::template Factor<decltype(i)::value>>());
    });
    return r;
  }
}

// ---- Vectors ------------------------------------------------------------------------------

template <int N, class Rng>
Eigen::Matrix<double, N, 1> random_normal_vector(Rng& rng) {
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, N, 1> z;
  for (int i = 0; i < N; ++i) z[i] = normal(rng);
  return z;
}

// A direction drawn uniformly on the unit sphere of R^N.
template <int N, class Rng>
Eigen::Matrix<double, N, 1> random_unit_vector(Rng& rng) {
  for (;;) {
    const Eigen::Matrix<double, N, 1> z = random_normal_vector<N>(rng);
    const double n = z.norm();
    if (n > 1e-3) return z / n;  // rejects the (improbable) near-zero draws
  }
}

// ---- Points and tangent vectors -----------------------------------------------------------

// A random point: the projection onto M of a standard normal vector in the ambient coordinates.
// That is uniform on S^2 and S^3 (rotation-invariant), N(0, I) on R^d, factor by factor on products.
template <StaticManifold M, class Rng>
typename M::Point random_point(Rng& rng) {
  for (;;) {
    const typename M::Point z = random_normal_vector<M::kAmbientDim>(rng);
    bool tiny_sphere_part = false;  // normalising a near-zero vector would lose accuracy
    if constexpr (IsProduct<M>::value) {
      M::for_each_factor([&](auto i) {
        using F = typename M::template Factor<decltype(i)::value>;
        if (!IsEuclidean<F>::value && M::template point<decltype(i)::value>(z).norm() < 1e-3)
          tiny_sphere_part = true;
      });
    } else if constexpr (!IsEuclidean<M>::value) {
      tiny_sphere_part = z.norm() < 1e-3;
    }
    if (!tiny_sphere_part) return M::project(z);
  }
}

// A tangent vector of exactly the given norm, in a uniformly random direction.
template <StaticManifold M, class Rng>
typename M::Tangent random_tangent_of_norm(Rng& rng, double norm) {
  return norm * random_unit_vector<M::kDim>(rng);
}

// A tangent vector in a uniformly random direction, its norm uniform in [0, max_norm].
template <StaticManifold M, class Rng>
typename M::Tangent random_tangent(Rng& rng, double max_norm) {
  std::uniform_real_distribution<double> uniform(0.0, max_norm);
  return random_tangent_of_norm<M>(rng, uniform(rng));
}

// A tangent vector whose part in every factor is shorter than `fraction` of that factor's
// injectivity radius (Euclidean parts: norm up to `euclidean_norm`), so that Log_g(Exp_g(v)) = v.
// Unlike random_tangent<M>(rng, fraction * injectivity_radius<M>()), this also reaches the long
// tangent vectors of S^2 factors in products that contain S^3.
template <StaticManifold M, class Rng>
typename M::Tangent random_tangent_inside(Rng& rng, double fraction, double euclidean_norm = 3.0) {
  if constexpr (IsProduct<M>::value) {
    typename M::Tangent v;
    M::for_each_factor([&](auto i) {
      constexpr std::size_t I = decltype(i)::value;
      M::template tangent<I>(v) =
          random_tangent_inside<typename M::template Factor<I>>(rng, fraction, euclidean_norm);
    });
    return v;
  } else if constexpr (IsEuclidean<M>::value) {
    return random_tangent<M>(rng, euclidean_norm);
  } else {
    return random_tangent<M>(rng, fraction * injectivity_radius<M>());
  }
}

// ---- Covariances and Gaussians ------------------------------------------------------------

// A random orthogonal n x n matrix (the Q factor of a Gaussian matrix, column signs fixed), and a
// symmetric positive definite n x n matrix Q diag(lambda) Q^T, every eigenvalue lambda uniform in
// [min_eig, max_eig] and Q a random rotation (so that it has no preferred axes). Compiled once
// (random.cpp) at dynamic size: Eigen's QR for each fixed size cost every test file using it
// about 6 s of compile time per dimension. The draws are those of random_normal_vector<n>, column
// by column, after the n eigenvalues.
Eigen::MatrixXd random_orthogonal(std::mt19937_64& rng, int n);
Eigen::MatrixXd random_spd(std::mt19937_64& rng, int n, double min_eig, double max_eig);

template <int N>
Eigen::Matrix<double, N, N> random_orthogonal(std::mt19937_64& rng) {
  return random_orthogonal(rng, N);
}

template <int N>
Eigen::Matrix<double, N, N> random_spd(std::mt19937_64& rng, double min_eig, double max_eig) {
  return random_spd(rng, N, min_eig, max_eig);
}

// A Gaussian with a random mean and a random covariance with eigenvalues in [min_eig, max_eig].
template <StaticManifold M, class Rng>
Gaussian<M> random_gaussian(Rng& rng, double min_eig, double max_eig) {
  const typename M::Point mean = random_point<M>(rng);
  return Gaussian<M>(mean, random_spd<M::kDim>(rng, min_eig, max_eig));
}

}  // namespace riemlab::test
