// The Gaussian mixture model (gmm.hpp).
#include "engine/mixture/gmm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace riemlab {

double detail::log_sum_exp(std::span<const double> a) {
  double top = -std::numeric_limits<double>::infinity();
  for (double v : a) top = std::max(top, v);
  if (!std::isfinite(top)) return top;
  double sum = 0.0;
  for (double v : a) sum += std::exp(v - top);
  return top + std::log(sum);
}

Gmm<Manifold>::Gmm(std::vector<double> priors, std::vector<Gaussian<Manifold>> components)
    : priors_(std::move(priors)), components_(std::move(components)) {
  if (components_.empty()) throw DataError("Gmm: no components");
  const std::string what = "Gmm on " + manifold().name();
  for (std::size_t k = 1; k < components_.size(); ++k)
    if (!(components_[k].manifold() == manifold()))
      throw DimensionError(what + ": component " + std::to_string(k) + " is on " +
                           components_[k].manifold().name());
  if (priors_.size() != components_.size())
    throw DimensionError(what + ": " + std::to_string(priors_.size()) + " priors for " +
                         std::to_string(components_.size()) + " components");
  double total = 0.0;
  for (std::size_t k = 0; k < priors_.size(); ++k) {
    if (!std::isfinite(priors_[k]) || priors_[k] < 0.0)
      throw DataError(what + ": prior " + std::to_string(k) + " is " + format(priors_[k]) +
                      " (priors must be finite and >= 0)");
    total += priors_[k];
  }
  if (!(std::abs(total - 1.0) <= kPriorSumTolerance))
    throw DataError(what + ": the priors sum to " + format(total) + " (must be 1 within " +
                    format(kPriorSumTolerance) + ")");
  // Rescaled to sum to 1, unless they already do to rounding (K ulps): priors that were
  // normalised once, such as a model file's, are kept bit for bit (docs/model-format.md).
  const double rounding =
      4.0 * static_cast<double>(priors_.size()) * std::numeric_limits<double>::epsilon();
  if (std::abs(total - 1.0) > rounding)
    for (double& p : priors_) p /= total;
}

double Gmm<Manifold>::log_joint(ConstVectorRef x, std::span<double> out) const {
  if (out.size() != size())
    throw DimensionError("Gmm::log_joint: output of size " + std::to_string(out.size()) +
                         " for " + std::to_string(size()) + " components");
  for (std::size_t k = 0; k < size(); ++k)
    out[k] = std::log(priors_[k]) + components_[k].log_density(x);
  return detail::log_sum_exp(out);
}

double Gmm<Manifold>::log_density(ConstVectorRef x) const {
  std::vector<double> terms(size());
  return log_joint(x, terms);
}

double Gmm<Manifold>::density(ConstVectorRef x) const { return std::exp(log_density(x)); }

std::vector<double> Gmm<Manifold>::responsibilities(ConstVectorRef x) const {
  std::vector<double> h(size());
  const double total = log_joint(x, h);
  for (double& v : h) v = std::exp(v - total);
  return h;
}

double Gmm<Manifold>::average_log_likelihood(ConstMatrixRef data) const {
  if (data.cols() == 0) throw DataError("Gmm::average_log_likelihood: no data points");
  manifold().check_point_size(data.rows(), "Gmm::average_log_likelihood: data points");
  std::vector<double> terms(size());
  double sum = 0.0;
  for (Eigen::Index n = 0; n < data.cols(); ++n) sum += log_joint(data.col(n), terms);
  return sum / static_cast<double>(data.cols());
}

}  // namespace riemlab
