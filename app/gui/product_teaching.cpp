#include "app/gui/product_teaching.hpp"

#include <vector>

#include "engine/manifold/sphere2.hpp"
#include "engine/typed/product.hpp"

namespace riemlab::gui {

std::optional<TeachingStepper> product_teaching(const FigureFields::ProductOf& subject) {
  std::vector<Gaussian<S2>> gs;
  for (std::size_t i = 0; i < subject.means.size() && i < subject.covariances.size(); ++i)
    gs.emplace_back(subject.means[i], subject.covariances[i]);
  if (gs.size() < 2) return {};
  return TeachingStepper("product of Gaussians (eqs. 12-15)", subject.initial,
                         [gs](const Eigen::Vector3d& at) {
                           ProductOptions<S2> one;
                           one.gauss_newton.max_iterations = 1;
                           one.gauss_newton.throw_if_not_converged = false;
                           one.initial = at;
                           return Eigen::Vector3d(product<S2>(gs, one).gaussian.mean());
                         });
}

}  // namespace riemlab::gui
