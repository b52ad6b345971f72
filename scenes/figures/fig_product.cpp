// Fig. 3: the log-likelihood of the product of two Gaussians on S^2 (eq. 12, P = 2) beside that of
// its single-Gaussian approximation N(mu~, Sigma~) (eqs. 13-15, Table II row 2), high red and low
// blue, on two spheres side by side; the Gaussians drawn as black ellipses on their tangent planes.
// (a) one mode. (b) several modes and a saddle point: Gauss-Newton started from several points
// converges to different modes or to the saddle; each start, its path and its end are marked.
//
// The approximation's heatmap is log N(x; mu~, Sigma~) shifted to agree with the true
// log-likelihood at mu~: L~(x) = L(mu~) - 1/2 Log_mu~(x)^T Sigma~^-1 Log_mu~(x). Where the two part
// is shown by contour lines of both at the same levels, on both spheres: L(mu~) - k^2 / 2 for
// k = 1, 2, ... (the approximation's k-sigma ellipses, dashed white; the true log-likelihood at the
// same levels, solid black), and in (b) the contour through the saddle (purple). Both panels use
// the same colour range, which spends its colours where the Gaussians are: from a little below the
// lowest true log-likelihood on the Gaussians' 1-sigma ellipses (blue) to the largest (red), or
// parameters.heatmap_range.
//
// The model and the panels both share are in product_figure.hpp, the true log-likelihood's batch
// evaluation in product_likelihood.hpp, its stationary points in product_stationary.hpp.
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/product_figure.hpp"
#include "scenes/figures/product_stationary.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/typed/product.hpp"

namespace riemlab::figures {
namespace {

using Vec3 = Eigen::Vector3d;
using detail::ProductFigure;
using detail::ProductParameters;
using detail::ascend_true_log_likelihood;
using detail::compute_product_figure;
using detail::gauss_newton_options;
using detail::gauss_newton_path;
using detail::hessian_eigenvalues;
using detail::kTrueContour;
using detail::product_panels;
using detail::read_product_parameters;
using detail::stationary_kind;
using detail::true_contours;

// Fig. 3a: ProductParameters (product_figure.hpp) without "starts".
struct ProductModeParameters final : FigureParametersOf<ProductModeParameters> {
  FigureHeader header;
  ProductParameters product;

  Figure build() const override;
  void visit(ParameterVisitor& v) override { product.visit(v); }
};

// Fig. 3b: ProductParameters with "starts": [point, ...], Gauss-Newton's starts.
struct ProductSaddleParameters final : FigureParametersOf<ProductSaddleParameters> {
  FigureHeader header;
  ProductParameters product;

  Figure build() const override;
  void visit(ParameterVisitor& v) override { product.visit(v); }
};

}  // namespace

std::unique_ptr<FigureParameters> read_fig3a(const json::Value& config) {
  auto out = std::make_unique<ProductModeParameters>();
  out->header = read_header(config);
  out->product = read_product_parameters(config["parameters"]);
  return out;
}

std::unique_ptr<FigureParameters> read_fig3b(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<ProductSaddleParameters>();
  out->header = read_header(config);
  out->product = read_product_parameters(p);
  for (const json::Value& s : p["starts"].as_array()) out->product.starts.push_back(read_sphere_point(s));
  return out;
}

Figure ProductModeParameters::build() const {
  const ProductFigure f = compute_product_figure(product);
  std::vector<std::string> notes;
  Figure fig = product_panels(header, product, f, "the product of two Gaussians on S², one mode",
                              "Log-likelihood of the product of two Gaussians on S^2: true (eq. 12, left) "
                              "and single-Gaussian approximation (right); one mode.", notes);
  notes.insert(notes.begin(), "contours at L(μ̃) − k²/2, k = 1, 2, …: solid the true log-likelihood, "
                              "dashed the approximation (its k-σ ellipses)");
  style::add_notes(fig.panels[0], notes);
  fig.convergence.back().note =
      "the product's Gauss-Newton converges linearly, not quadratically: its weights, the transported precisions, "
      "are the curvature of " + style::eq(12) + " only along the geodesics from the means, so each step leaves a "
      "fraction of the error, and it takes a few more than 5 steps to |Δ| < 10⁻⁶, more to 10⁻¹⁰";
  fig.framing = {{0, 1}};
  return fig;
}

namespace {

// What Fig. 3b finds from the starts: where the product's Gauss-Newton ends (a saddle or a mode
// of eq. 12), and the true modes by gradient ascent on eq. (12).
struct StartsFound {
  json::Value starts;
  std::vector<ConvergenceReport> reports;
  std::vector<Vec3> saddles, modes;
  double saddle_value = -std::numeric_limits<double>::infinity();
};

// The product's Gauss-Newton from `start`, drawn on the left panel (its path, the start ring,
// the end a disc at a mode or a diamond elsewhere); the true mode above the start found.
void run_from_start(const ProductParameters& p, const ProductFigure& f, const Vec3& start, render::Scene& left,
                    StartsFound& found) {
  ProductOptions<S2> options;
  options.initial = start;
  options.gauss_newton = gauss_newton_options(p);
  options.gauss_newton.throw_if_not_converged = false;
  const Estimate<S2> e = product<S2>(f.gaussians, options);
  const std::vector<Vec3> path = gauss_newton_path(f.gaussians, start, options.gauss_newton);
  const Vec3 end = e.gaussian.mean();
  const std::string kind = stationary_kind(hessian_eigenvalues(f.gaussians, end));
  const double value = product_log_likelihood<S2>(f.gaussians, end);
  if (kind == "saddle") {
    found.saddles.push_back(end);
    found.saddle_value = std::max(found.saddle_value, value);
  }
  found.reports.push_back(e.report);

  std::vector<Eigen::Vector3f> line;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const std::vector<Eigen::Vector3f> arc = geodesic_arc(path[i], path[i + 1], 16);
    line.insert(line.end(), arc.begin() + (i ? 1 : 0), arc.end());
  }
  left.polylines.push_back(polyline(std::move(line), palette::white, 2.5f));
  left.markers.push_back(marker(start, palette::white, 14.0f, render::MarkerShape::ring));
  left.markers.push_back(marker(end, kind == "mode" ? palette::white : palette::purple, 16.0f,
                                kind == "mode" ? render::MarkerShape::disc : render::MarkerShape::diamond));
  // The true log-likelihood's own local maximum from this start (gradient ascent on eq. 12).
  const Vec3 top = ascend_true_log_likelihood(f.gaussians, start);
  if (stationary_kind(hessian_eigenvalues(f.gaussians, top)) == "mode" &&
      std::none_of(found.modes.begin(), found.modes.end(), [&](const Vec3& m) { return S2::distance(m, top) < 1e-4; }))
    found.modes.push_back(top);

  json::Value entry;
  entry.set("start", to_json(start));
  entry.set("converged_to", to_json(end));
  entry.set("kind", kind);
  entry.set("log_likelihood", value);
  entry.set("hessian_eigenvalues", to_json(hessian_eigenvalues(f.gaussians, end)));
  entry.set("report", to_json(e.report));
  json::Value iterates;
  for (const Vec3& x : path) iterates.push_back(to_json(x));
  entry.set("path", std::move(iterates));
  found.starts.push_back(std::move(entry));
}

// The contour through the saddle (the level set of its value, which crosses itself there) and,
// half way up to the modes, a closed contour around each mode.
void draw_saddle_contours(Figure& fig, const ProductFigure& f, const StartsFound& found) {
  if (found.saddles.empty()) return;
  for (render::Scene& panel : fig.panels)
    for (std::vector<Eigen::Vector3f>& line : true_contours(f.truth, {found.saddle_value}))
      panel.polylines.push_back(polyline(std::move(line), palette::purple, 3.0f));
  fig.numbers.set("saddle_contour_level", found.saddle_value);
  double mode_value = -std::numeric_limits<double>::infinity();
  for (const Vec3& m : found.modes) mode_value = std::max(mode_value, product_log_likelihood<S2>(f.gaussians, m));
  if (!found.modes.empty() && mode_value > found.saddle_value) {
    const double between = 0.5 * (found.saddle_value + mode_value);
    for (render::Scene& panel : fig.panels)
      for (std::vector<Eigen::Vector3f>& line : true_contours(f.truth, {between}))
        panel.polylines.push_back(polyline(std::move(line), kTrueContour, 2.0f));
    fig.numbers.set("contour_between_saddle_and_modes", between);
  }
}

// The modes marked on both panels, and the true stationary points' numbers.
json::Value stationary_points(Figure& fig, const ProductFigure& f, const StartsFound& found) {
  json::Value stationary, mode_list, saddle_list;
  for (const Vec3& m : found.modes) {
    for (render::Scene& panel : fig.panels) panel.markers.push_back(marker(m, palette::white, 16.0f));
    json::Value e;
    e.set("point", to_json(m));
    e.set("log_likelihood", product_log_likelihood<S2>(f.gaussians, m));
    e.set("hessian_eigenvalues", to_json(hessian_eigenvalues(f.gaussians, m)));
    mode_list.push_back(std::move(e));
  }
  const Vec3* listed = nullptr;  // the saddle listed last
  for (const Vec3& x : found.saddles) {
    if (listed && S2::distance(x, *listed) < 1e-6) continue;
    listed = &x;
    json::Value e;
    e.set("point", to_json(x));
    e.set("log_likelihood", product_log_likelihood<S2>(f.gaussians, x));
    saddle_list.push_back(std::move(e));
  }
  stationary.set("modes", std::move(mode_list));
  stationary.set("modes_found_by", "gradient ascent on eq. (12) from each start (not the product's Gauss-Newton)");
  stationary.set("saddles", std::move(saddle_list));
  return stationary;
}

}  // namespace

Figure ProductSaddleParameters::build() const {
  const ProductFigure f = compute_product_figure(product);
  std::vector<std::string> far_side;
  Figure fig = product_panels(header, product, f, "the product of two Gaussians on S², two modes and a saddle",
                              "Log-likelihood of the product of two Gaussians on S^2 with several "
                              "modes and a saddle point; Gauss-Newton from several starts.", far_side);
  StartsFound found;
  for (const Vec3& s : product.starts) run_from_start(product, f, s, fig.panels[0], found);
  draw_saddle_contours(fig, f, found);
  fig.numbers.set("gauss_newton_starts", std::move(found.starts));
  fig.numbers.set("true_stationary_points", stationary_points(fig, f, found));
  const std::string why =
      "the product's Gauss-Newton converges to the saddle of " + style::eq(12) + ", not to its modes: its weights "
      "(the transported precisions) are the curvature of " + style::eq(12) + " only along the geodesics from the "
      "means; across the geodesic, beyond 90° from μ_1, the true log-likelihood curves up and the weights do not see "
      "it. So off the symmetry line each step removes only a small fraction of the error (linear convergence, rate "
      "near 1): about 160 iterations; from starts on the line, 2";
  fig.convergence.back().note = why;
  record_convergence(fig, "product", "the product from each of the " + std::to_string(found.reports.size()) +
                     " starts (the rings)", found.reports, why);
  std::vector<std::string> left_notes = {
      "rings: starts of the product's Gauss-Newton (" + style::eqs(13, 15) + "); white: its paths, to the saddle",
      "discs: the modes of " + style::eq(12) + "; purple: the saddle and the contour through it"};
  left_notes.insert(left_notes.end(), far_side.begin(), far_side.end());
  style::add_notes(fig.panels[0], left_notes);
  style::add_notes(fig.panels[1], {"contours: solid the true log-likelihood, dashed the approximation"});
  fig.framing = {{0, 1}};
  return fig;
}

}  // namespace riemlab::figures
