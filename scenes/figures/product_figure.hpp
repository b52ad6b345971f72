// Fig. 3's parameters, model and its two panels (fig_product.cpp): the configuration's Gaussians on
// S^2, their product N(mu~, Sigma~) by Gauss-Newton (eqs. 13-15), the colour range, the contour levels
// L(mu~) - k^2 / 2 and the true log-likelihood's contours at them; the panels, the true
// log-likelihood (eq. 12) beside the approximation, and the figure's numbers. Internal to the
// figures.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scenes/figures/figure.hpp"
#include "scenes/figures/figure_parameters.hpp"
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

// Fig. 3's parameters: {"gaussians": [{"mean": point, "covariance": 2 x 2}, ...] (2 to
// render::kMaxFieldTerms), "initial": point (the first mean), "max_iterations": 1-100000 (100),
// "heatmap_range": [low, high] (from the Gaussians), "contours": 0-12 (6), "ellipse_sigma":
// 0.1-3 (1)}, and for Fig. 3b "starts": [point, ...].
struct ProductParameters {
  std::vector<Eigen::Vector3d> means;        // of the Gaussians
  std::vector<Eigen::Matrix2d> covariances;  // of the Gaussians
  Eigen::Vector3d initial = Eigen::Vector3d::UnitZ();
  bool has_initial = false;  // whether the file gave "initial"
  int max_iterations = GaussNewtonOptions{}.max_iterations;
  std::optional<Eigen::Vector2d> heatmap_range;
  int contours = 6;  // the number of contour levels tried, k = 1 .. contours
  double ellipse_sigma = 1.0;
  std::vector<Eigen::Vector3d> starts;  // Fig. 3b's Gauss-Newton starts

  std::vector<Gaussian<S2>> gaussians() const;
  // The product's initial point: "initial", or the first Gaussian's mean (of gs = gaussians(), as
  // projected by the Gaussian).
  Eigen::Vector3d effective_initial(const std::vector<Gaussian<S2>>& gs) const;
  // The Gaussians, initial (if given), the starts, the scalars and the product.
  void visit(ParameterVisitor& v);
};

// Everything but "starts" (Fig. 3b reads them after).
ProductParameters read_product_parameters(const json::Value& p);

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

// How far the true contour at each sigma level is from the approximation's ellipse there:
// [{"k", "level", "largest_distance_rad"}], the largest over the contour's points within 2 rad of
// mu~ of the angle to the nearest of 720 points of the ellipse.
json::Value contour_departures(const ProductFigure& f);

// The product's Gauss-Newton options: p.max_iterations.
GaussNewtonOptions gauss_newton_options(const ProductParameters& p);

// The figure's model from its parameters.
ProductFigure compute_product_figure(const ProductParameters& p);

// The two panels: true log-likelihood (left) and the approximation (right). `far_side` gets the
// notes for Gaussians the picture cannot show.
Figure product_panels(const FigureHeader& header, const ProductParameters& p, const ProductFigure& f,
                      const std::string& title, const std::string& caption,
                      std::vector<std::string>& far_side);

}  // namespace riemlab::figures::detail
