#include "tests/support/random.hpp"

#include <Eigen/QR>

namespace riemlab::test {

Eigen::MatrixXd random_orthogonal(std::mt19937_64& rng, int n) {
  Eigen::MatrixXd a(n, n);
  for (int j = 0; j < n; ++j) {
    std::normal_distribution<double> normal;  // a fresh one per column, as random_normal_vector
    for (int i = 0; i < n; ++i) a(i, j) = normal(rng);
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  Eigen::MatrixXd q = qr.householderQ();
  for (int j = 0; j < n; ++j)
    if (qr.matrixQR()(j, j) < 0.0) q.col(j) = -q.col(j);
  return q;
}

Eigen::MatrixXd random_spd(std::mt19937_64& rng, int n, double min_eig, double max_eig) {
  std::uniform_real_distribution<double> uniform(min_eig, max_eig);
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i) lambda[i] = uniform(rng);
  const Eigen::MatrixXd q = random_orthogonal(rng, n);
  const Eigen::MatrixXd s = q * lambda.asDiagonal() * q.transpose();
  return 0.5 * (s + s.transpose());
}

}  // namespace riemlab::test
