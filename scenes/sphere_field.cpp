#include "scenes/sphere_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "engine/errors.hpp"
#include "render/sphere_mesh.hpp"

namespace riemlab::scenes {
namespace {
constexpr int kRangeMeshLevels = 5;
}

double SphereFieldModel::value(const Eigen::Vector3d& x) const {
  if (gaussians.empty()) throw std::logic_error("SphereFieldModel: no Gaussians");
  if (kind != FieldKind::mixture) {
    double sum = 0.0;  // eq. (12): sum_p log N(x; mu_p, Sigma_p); one term for a single Gaussian
    for (const auto& g : gaussians) sum += g.log_density(x);
    return sum;
  }
  // log sum_k pi_k N_k(x), shifted by the largest term so that nothing underflows.
  std::vector<double> terms;
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < gaussians.size(); ++k) {
    terms.push_back(std::log(weights.at(k)) + gaussians[k].log_density(x));
    top = std::max(top, terms.back());
  }
  double sum = 0.0;
  for (double t : terms) sum += std::exp(t - top);
  return top + std::log(sum);
}

namespace {

// Smallest and largest value of the field at the mesh vertices that `seen_by` sees (all of them
// without a camera); infinities if it sees none.
std::pair<double, double> extremes(const SphereFieldModel& model, const render::Camera* seen_by) {
  const render::SphereMesh& mesh = render::cached_sphere_mesh(kRangeMeshLevels);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const Eigen::Vector3d eye = seen_by != nullptr ? seen_by->eye() : Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& p : mesh.positions) {
    const Eigen::Vector3d x = p.cast<double>().normalized();
    if (seen_by != nullptr) {
      // x is on the visible side if it faces the eye (perspective) or the view direction (ortho).
      const bool front = seen_by->orthographic ? x.dot(seen_by->forward()) < 0.0 : x.dot(eye) > 1.0;
      if (!front) continue;
    }
    double v = 0.0;
    try {
      v = model.value(x);
    } catch (const DomainError&) {
      continue;  // the antipode of a mean (cut locus): Log, hence the field, is undefined there
    }
    if (std::isnan(v)) {
      throw DomainError("the field is NaN at " + format(x) + " on the sphere");
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

}  // namespace

std::pair<double, double> SphereFieldModel::range(const render::Camera* seen_by) const {
  auto [lo, hi] = extremes(*this, seen_by);
  if (seen_by != nullptr && !(lo <= hi)) std::tie(lo, hi) = extremes(*this, nullptr);  // none seen
  if (!(lo <= hi)) throw DomainError("the field is undefined at every vertex of the sphere");
  if (!std::isfinite(lo) || !std::isfinite(hi) || std::max(-lo, hi) > render::kMaxFieldMagnitude) {
    throw DomainError("the field ranges over [" + format(lo) + ", " + format(hi) +
                      "] on the sphere, beyond the +-" + format(render::kMaxFieldMagnitude) +
                      " a heatmap can draw");
  }
  if (render::drawable_range(lo, hi)) return {lo, hi};
  // A flat field (a very wide Gaussian, equal values everywhere): drawn in the middle colour of
  // a range centred on its value.
  const double mid = 0.5 * (lo + hi);
  const double half = std::max(0.5, 1e-3 * std::abs(mid));
  return {mid - half, mid + half};
}

void SphereFieldModel::set_weights(std::vector<double> w) {
  if (w.size() != gaussians.size()) {
    throw std::invalid_argument("SphereFieldModel: " + std::to_string(w.size()) + " weights for " +
                                std::to_string(gaussians.size()) + " Gaussians");
  }
  double largest = 0.0;
  for (double x : w) {
    if (!(x > 0.0) || !std::isfinite(x)) {
      throw DomainError("mixture weights must be positive and finite, got " + format(x));
    }
    largest = std::max(largest, x);
  }
  // Scaled by the largest first, so that weights near the top of the doubles ([1e308, 1e308])
  // do not overflow their sum.
  double total = 0.0;
  for (double& x : w) total += (x /= largest);
  for (double& x : w) x /= total;
  weights = std::move(w);
}

render::SphereField SphereFieldModel::to_render() const {
  if (gaussians.size() > static_cast<std::size_t>(render::kMaxFieldTerms)) {
    throw std::invalid_argument("a heatmap field has at most " +
                                std::to_string(render::kMaxFieldTerms) + " Gaussians, got " +
                                std::to_string(gaussians.size()));
  }
  render::SphereField field;
  field.combine = kind == FieldKind::mixture ? render::FieldCombine::log_sum_exp
                                             : render::FieldCombine::sum;
  for (std::size_t k = 0; k < gaussians.size(); ++k) {
    const auto& g = gaussians[k];
    render::FieldTerm term;
    term.rotation = Sphere2::rotation_from_origin(g.mean()).cast<float>();
    term.precision = g.precision().cast<float>();
    double constant = g.log_normalizer();
    if (kind == FieldKind::mixture) constant += std::log(weights.at(k));
    term.constant = static_cast<float>(constant);
    field.terms.push_back(term);
  }
  return field;
}

}  // namespace riemlab::scenes
