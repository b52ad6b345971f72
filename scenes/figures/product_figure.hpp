// Fig. 3's model and its two panels (fig_product.cpp): the configuration's Gaussians on S^2, their
// product N(mu~, Sigma~) by Gauss-Newton (eqs. 13-15), the colour range, the contour levels
// L(mu~) - k^2 / 2 and the true log-likelihood's contours at them; the panels, the true
// log-likelihood (eq. 12) beside the approximation, and the figure's numbers. Internal to the
// figures.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "scenes/figures/figure.hpp"
#include "scenes/figures/sphere_contours.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/gaussian/gauss_newton.hpp"
#include "engine/io/json.hpp"
#include "engine/typed/product.hpp"
#include "render/scene.hpp"

namespace riemlab::figures::detail {

// The colour of the true log-likelihood's contours.
inline const render::Color kTrueContour = render::rgba(0.05f, 0.05f, 0.05f, 0.85f);

using Contours = std::vector<std::vector<Eigen::Vector3f>>;

struct ProductFigure {
  std::vector<Gaussian<S2>> gaussians;
  Estimate<S2> product;
  Eigen::Vector3d initial;
  double log_likelihood_at_product = 0;
  SphereSamples samples;
  Eigen::Vector2d range;         // the heatmaps' colour range
  std::vector<double> sigma_levels;  // k of the contour levels L(mu~) - k^2 / 2
  SphereGrid truth;                  // the true log-likelihood (eq. 12) on a grid
  std::vector<Contours> sigma_contours;  // its contours at each of the sigma levels
};

// The true log-likelihood's contours at `levels`.
Contours true_contours(const SphereGrid& grid, const std::vector<double>& levels);

// The product's Gauss-Newton options: parameters.max_iterations.
GaussNewtonOptions gauss_newton_options(const json::Value& p);

// The figure's model from its parameters.
ProductFigure compute_product_figure(const json::Value& p);

// The two panels: true log-likelihood (left) and the approximation (right). `far_side` gets the
// notes for Gaussians the picture cannot show.
Figure product_panels(const json::Value& config, const ProductFigure& f, const std::string& title,
                      const std::string& caption, std::vector<std::string>& far_side);

}  // namespace riemlab::figures::detail
