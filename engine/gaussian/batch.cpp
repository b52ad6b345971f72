// The Gaussian over many points at once (batch.hpp).
#include "engine/gaussian/batch.hpp"

#include <algorithm>
#include <string>

#include "engine/manifold/simd_sphere2.hpp"
#include "engine/manifold/sphere2.hpp"

namespace riemlab {
namespace {

// out[i] = offset + factor * Log_mu(x_i)^T P Log_mu(x_i) for i in [begin, end) on S^2, the points
// contiguous; lanes the kernel flags are recomputed by `exact` (the per-point function).
template <class Exact>
void s2_quadratic_range(const double* rotation, const double* precision, double offset,
                        double factor, const double* points, double* out, std::size_t begin,
                        std::size_t end, std::string_view operation, const Exact& exact) {
  double flags[simd::kBlock];
  for (std::size_t b = begin; b < end; b += simd::kBlock) {
    const std::size_t m = std::min(simd::kBlock, end - b);
    if (!simd::s2_quadratic_block(rotation, precision, offset, factor, points + 3 * b, &out[b],
                                  m, flags))
      continue;
    for (std::size_t j = 0; j < m; ++j)
      if (flags[j] != 0.0)
        out[b + j] = detail::at_index(operation, b + j, [&] { return exact(b + j); });
  }
}

// offset + factor * (squared Mahalanobis distance) at every column: on a single S^2 factor with
// contiguous columns the kernel, elsewhere `exact` at every point.
template <class Exact>
void gaussian_many(const Gaussian<Manifold>& gaussian, ConstMatrixRef points,
                   Eigen::Ref<Eigen::VectorXd> out, const BatchOptions& options,
                   std::string_view operation, double offset, double factor, const Exact& exact) {
  const Manifold& m = gaussian.manifold();
  detail::check_batch_sizes(points.cols(), out.size(), operation);
  m.check_point_size(points.rows(), std::string(operation) + ": points");
  const bool s2 = m.factor_count() == 1 && m.factor(0).name() == "S2" &&
                  points.outerStride() == 3;
  if (s2) {
    // R_e^mu as the Gaussian's own maps compute it (the same function of the same mean).
    const Sphere2::Rotation rotation =
        Sphere2::rotation_from_origin(Eigen::Vector3d(gaussian.mean()));
    const double* precision = gaussian.precision().data();
    detail::for_chunks(points.cols(), options, [&](std::size_t begin, std::size_t end) {
      s2_quadratic_range(rotation.data(), precision, offset, factor, points.data(), out.data(),
                         begin, end, operation, exact);
    });
    return;
  }
  detail::for_chunks(points.cols(), options, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      out[i] = detail::at_index(operation, i, [&] { return exact(i); });
  });
}

}  // namespace

void mahalanobis_squared_many(const Gaussian<Manifold>& gaussian, ConstMatrixRef points,
                              Eigen::Ref<Eigen::VectorXd> out, const BatchOptions& options) {
  gaussian_many(gaussian, points, out, options, "mahalanobis_squared_many", 0.0, 1.0,
                [&](std::size_t i) { return gaussian.mahalanobis_squared(points.col(i)); });
}

void log_density_many(const Gaussian<Manifold>& gaussian, ConstMatrixRef points,
                      Eigen::Ref<Eigen::VectorXd> out, const BatchOptions& options) {
  gaussian_many(gaussian, points, out, options, "log_density_many", gaussian.log_normalizer(),
                -0.5, [&](std::size_t i) { return gaussian.log_density(points.col(i)); });
}

void s2_quadratic_form_many(const Eigen::Matrix3d& rotation, const Eigen::Matrix2d& precision,
                            double offset, double factor, std::span<const Eigen::Vector3d> points,
                            std::span<double> out, const BatchOptions& options) {
  constexpr std::string_view op = "s2_quadratic_form_many";
  detail::check_batch_sizes(points.size(), out.size(), op);
  const auto exact = [&](std::size_t i) {
    Sphere2::check_point(points[i], "S2 Log_g: argument x");
    const Sphere2::Tangent v = Sphere2::log_e(rotation.transpose() * points[i]);
    return offset + factor * v.dot(precision * v);
  };
  const double* data = points.empty() ? nullptr : points[0].data();
  detail::for_chunks(points.size(), options, [&](std::size_t begin, std::size_t end) {
    s2_quadratic_range(rotation.data(), precision.data(), offset, factor, data, out.data(), begin,
                       end, op, exact);
  });
}

}  // namespace riemlab
