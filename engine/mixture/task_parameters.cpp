// Task parameters, eqs. (26)-(27) (task_parameters.hpp).
#include "engine/mixture/task_parameters.hpp"

#include <optional>
#include <string>

#include "engine/linalg/inverse.hpp"

namespace riemlab {
namespace {

Eigen::VectorXd checked_origin(const Manifold& m, ConstVectorRef b) {
  const std::string what = "TaskParameters on " + m.name() + ": origin b";
  m.check_point_size(b.size(), what);
  m.check_point(b, what);
  return m.project(b);
}

void check_same(const Manifold& frame, const Manifold& other, std::string_view what) {
  if (!(frame == other))
    throw DimensionError("TaskParameters on " + frame.name() + ": " + std::string(what) +
                         " is on " + other.name());
}

}  // namespace

TaskParameters<Manifold>::TaskParameters(const Manifold& m, ConstMatrixRef a, ConstVectorRef b)
    : manifold_(m), a_(a), b_(checked_origin(m, b)) {
  const std::string what = "TaskParameters on " + m.name();
  m.check_matrix_size(a.rows(), a.cols(), what + ": A");
  if (!a_.allFinite()) throw DataError(what + ": A " + format(a_) + " is not finite");
  const std::optional<Eigen::MatrixXd> inverse = inverse_if_invertible(a_);
  if (!inverse) throw DataError(what + ": A " + format(a_) + " is not invertible");
  a_inverse_ = *inverse;
}

TaskParameters<Manifold> TaskParameters<Manifold>::translation(const Manifold& m,
                                                               ConstVectorRef b) {
  return TaskParameters(m, Eigen::MatrixXd::Identity(m.dim(), m.dim()), b);
}

Eigen::VectorXd TaskParameters<Manifold>::to_global(ConstVectorRef local) const {
  manifold_.check_point_size(local.size(), "TaskParameters::to_global: point");
  manifold_.check_point(local, "TaskParameters::to_global: point");
  const Eigen::VectorXd v = a_ * manifold_.log(manifold_.origin(), manifold_.project(local));
  return manifold_.exp(b_, v);
}

Eigen::VectorXd TaskParameters<Manifold>::to_local(ConstVectorRef global) const {
  manifold_.check_point_size(global.size(), "TaskParameters::to_local: point");
  manifold_.check_point(global, "TaskParameters::to_local: point");
  const Eigen::VectorXd v = a_inverse_ * manifold_.log(b_, manifold_.project(global));
  return manifold_.exp(manifold_.origin(), v);
}

Gaussian<Manifold> TaskParameters<Manifold>::to_global(const Gaussian<Manifold>& local) const {
  check_same(manifold_, local.manifold(), "the Gaussian");
  const Eigen::VectorXd v = a_ * manifold_.log(manifold_.origin(), local.mean());
  const Eigen::VectorXd mu = manifold_.exp(b_, v);
  const Eigen::MatrixXd r = manifold_.transport(b_, mu);
  const Eigen::MatrixXd sigma = r * a_ * local.covariance() * a_.transpose() * r.transpose();
  return Gaussian<Manifold>(manifold_, mu, 0.5 * (sigma + sigma.transpose()));
}

Gmm<Manifold> TaskParameters<Manifold>::to_global(const Gmm<Manifold>& local) const {
  check_same(manifold_, local.manifold(), "the GMM");
  std::vector<Gaussian<Manifold>> moved;
  moved.reserve(local.size());
  for (const Gaussian<Manifold>& g : local.components()) moved.push_back(to_global(g));
  return Gmm<Manifold>(local.priors(), std::move(moved));
}

}  // namespace riemlab
