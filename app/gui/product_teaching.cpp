#include "app/gui/product_teaching.hpp"

#include <vector>

#include "engine/manifold/sphere2.hpp"
#include "engine/typed/product.hpp"
#include "scenes/figures/config_reader.hpp"

namespace riemlab::gui {

std::optional<TeachingStepper> product_teaching(std::string_view figure, const json::Value& config,
                                                const FigureParameters& parameters) {
  const json::Value* p = config.find("parameters");
  if (p == nullptr || !p->contains("gaussians") || figure.substr(0, 4) != "fig3") return {};
  std::vector<Gaussian<S2>> gs;
  for (const GaussianSpec& g : parameters.gaussians) {
    if (g.mean.text().rfind("parameters.gaussians[", 0) != 0) continue;
    gs.emplace_back(point_at(config, g.mean), matrix_at(config, g.covariance));
  }
  if (gs.size() < 2) return {};
  const Eigen::Vector3d initial =
      p->contains("initial") ? figures::read_sphere_point((*p)["initial"]) : gs[0].mean();
  return TeachingStepper("product of Gaussians (eqs. 12-15)", initial,
                         [gs](const Eigen::Vector3d& at) {
                           ProductOptions<S2> one;
                           one.gauss_newton.max_iterations = 1;
                           one.gauss_newton.throw_if_not_converged = false;
                           one.initial = at;
                           return Eigen::Vector3d(product<S2>(gs, one).gaussian.mean());
                         });
}

}  // namespace riemlab::gui
