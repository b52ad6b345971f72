#include "scenes/sphere_curves.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <numbers>

namespace riemlab::scenes {
namespace {

std::vector<Sphere2::Tangent> contour_vectors(const Gaussian<Sphere2>& gaussian, double k,
                                              int samples) {
  const Eigen::Matrix2d l = Eigen::LLT<Eigen::Matrix2d>(gaussian.covariance()).matrixL();
  std::vector<Sphere2::Tangent> out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) {
    const double theta = 2.0 * std::numbers::pi * i / samples;
    out.push_back(k * l * Eigen::Vector2d(std::cos(theta), std::sin(theta)));
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector3f> geodesic(const Eigen::Vector3d& g, const Eigen::Vector3d& h,
                                      int samples) {
  const Sphere2::Tangent v = Sphere2::log(g, h);
  std::vector<Eigen::Vector3f> out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) {
    const double t = samples > 1 ? static_cast<double>(i) / (samples - 1) : 0.0;
    out.push_back(Sphere2::exp(g, Sphere2::Tangent(t * v)).cast<float>());
  }
  return out;
}

std::vector<Eigen::Vector3f> tangent_contour(const Gaussian<Sphere2>& gaussian, double k,
                                             int samples) {
  const Eigen::Vector3d mu = gaussian.mean();
  const Sphere2::Basis basis = Sphere2::tangent_basis(mu);
  std::vector<Eigen::Vector3f> out;
  for (const auto& v : contour_vectors(gaussian, k, samples)) {
    out.push_back((mu + basis * v).cast<float>());
  }
  return out;
}

std::vector<Eigen::Vector3f> sphere_contour(const Gaussian<Sphere2>& gaussian, double k,
                                            int samples) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& v : contour_vectors(gaussian, k, samples)) {
    out.push_back(Sphere2::exp(gaussian.mean(), v).cast<float>());
  }
  return out;
}

}  // namespace riemlab::scenes
