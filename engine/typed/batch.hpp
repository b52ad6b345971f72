// The batch maps (Log_g, Exp_g of many points, eqs. 1-2) and the Gaussian at many points
// (eq. 6) over spans of fixed-size vectors: typed front ends of manifold/batch.hpp and
// gaussian/batch.hpp. The spans are the engine's matrices as they are (no copy).
#pragma once

#include <span>

#include "engine/gaussian/batch.hpp"
#include "engine/manifold/batch.hpp"
#include "engine/typed/gaussian.hpp"

namespace riemlab {

// out[i] = Log_g(points[i]) (eq. 2).
template <StaticManifold M>
void log_many(const typename M::Point& g, std::span<const typename M::Point> points,
              std::span<typename M::Tangent> out, const BatchOptions& options = {}) {
  riemlab::log_many(runtime_manifold<M>(), g, columns<M>(points), columns(out), options);
}

// out[i] = Exp_g(tangents[i]) (eq. 1).
template <StaticManifold M>
void exp_many(const typename M::Point& g, std::span<const typename M::Tangent> tangents,
              std::span<typename M::Point> out, const BatchOptions& options = {}) {
  const Eigen::Map<const Eigen::MatrixXd> v(tangents.empty() ? nullptr : tangents.data()->data(),
                                            M::kDim, static_cast<Eigen::Index>(tangents.size()));
  riemlab::exp_many(runtime_manifold<M>(), g, v, columns(out), options);
}

// out[i] = Log_mu(x_i)^T Sigma^-1 Log_mu(x_i).
template <StaticManifold M>
void mahalanobis_squared_many(const Gaussian<M>& gaussian,
                              std::span<const typename M::Point> points, std::span<double> out,
                              const BatchOptions& options = {}) {
  riemlab::mahalanobis_squared_many(
      gaussian.runtime(), columns<M>(points),
      Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size())), options);
}

// out[i] = log N_M(x_i; mu, Sigma) (eq. 6).
template <StaticManifold M>
void log_density_many(const Gaussian<M>& gaussian, std::span<const typename M::Point> points,
                      std::span<double> out, const BatchOptions& options = {}) {
  riemlab::log_density_many(
      gaussian.runtime(), columns<M>(points),
      Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size())), options);
}

}  // namespace riemlab
