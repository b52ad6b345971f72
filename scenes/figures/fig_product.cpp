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
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "scenes/figures/config_reader.hpp"
#include "scenes/json_fields.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/framing.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_contours.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/typed/batch.hpp"
#include "engine/typed/product.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::figures {
namespace {

using Vec3 = Eigen::Vector3d;

const render::Color kTrueContour = render::rgba(0.05f, 0.05f, 0.05f, 0.85f);
const render::Color kApproximationContour = render::rgba(1.0f, 1.0f, 1.0f, 0.95f);

std::vector<Gaussian<S2>> read_gaussians(const json::Value& list) {
  std::vector<Gaussian<S2>> out;
  for (const json::Value& g : list.as_array())
    out.emplace_back(read_sphere_point(g["mean"]), Eigen::Matrix2d(scenes::read_covariance(g["covariance"], 2)));
  if (out.size() < 2)
    throw json::TypeError(list.path() + ": a product needs at least two Gaussians, got " +
                          std::to_string(out.size()));
  if (out.size() > static_cast<std::size_t>(render::kMaxFieldTerms))
    throw json::TypeError(list.path() + ": at most " + std::to_string(render::kMaxFieldTerms) +
                          " Gaussians can be drawn as one heatmap");
  return out;
}

// Hessian of the true log-likelihood at x in tangent coordinates (central differences of
// L(Exp_x(v))): both eigenvalues negative at a mode, of both signs at a saddle.
Eigen::Vector2d hessian_eigenvalues(const std::vector<Gaussian<S2>>& gs, const Vec3& x) {
  const double h = 1e-4;
  auto f = [&](double a, double b) {
    return product_log_likelihood<S2>(gs, S2::exp(x, Eigen::Vector2d(a, b)));
  };
  Eigen::Matrix2d hess;
  const double f0 = f(0, 0);
  hess(0, 0) = (f(h, 0) - 2 * f0 + f(-h, 0)) / (h * h);
  hess(1, 1) = (f(0, h) - 2 * f0 + f(0, -h)) / (h * h);
  hess(0, 1) = hess(1, 0) = (f(h, h) - f(h, -h) - f(-h, h) + f(-h, -h)) / (4 * h * h);
  return symmetric_eigen<2>(hess).values;
}

std::string stationary_kind(const Eigen::Vector2d& eigenvalues) {
  if (eigenvalues.maxCoeff() < 0) return "mode";
  if (eigenvalues.minCoeff() > 0) return "minimum";
  return "saddle";
}

// The Gauss-Newton iterates of the product from `start`: each step of the loop depends only on
// the current estimate, so running one iteration at a time from the last iterate retraces it.
std::vector<Vec3> gauss_newton_path(const std::vector<Gaussian<S2>>& gs, const Vec3& start,
                                    const GaussNewtonOptions& gn) {
  std::vector<Vec3> path{start};
  ProductOptions<S2> one;
  one.gauss_newton.max_iterations = 1;
  one.gauss_newton.throw_if_not_converged = false;
  for (int i = 0; i < gn.max_iterations; ++i) {
    one.initial = path.back();
    const Estimate<S2> e = product<S2>(gs, one);
    path.push_back(e.gaussian.mean());
    if (e.report.final_step < gn.tolerance) break;
  }
  return path;
}

Vec3 vec3_of(const json::Value& v) {
  const std::vector<double> x = v.numbers(3);
  return Vec3(x[0], x[1], x[2]);
}

// A local maximum of the true log-likelihood (eq. 12) from `start`, by gradient ascent on the
// sphere (central differences in T_x, a step halved until L increases): what the modes of the true
// heatmap are, found without the product's Gauss-Newton.
Vec3 ascend_true_log_likelihood(const std::vector<Gaussian<S2>>& gs, Vec3 x) {
  const auto f = [&](const Vec3& y) { return product_log_likelihood<S2>(gs, y); };
  double step = 0.05;
  // At most 2000 steps: the shipped Fig. 3b's ascents end (|gradient| < 1e-8) within 300; an
  // ill-conditioned configuration (a covariance of 5.5 beside one of 0.04) zigzagged for 20,000.
  for (int i = 0; i < 2000 && step > 1e-14; ++i) {
    const double h = 1e-6;
    const Eigen::Vector2d g((f(S2::exp(x, Eigen::Vector2d(h, 0))) - f(S2::exp(x, Eigen::Vector2d(-h, 0)))) / (2 * h),
                            (f(S2::exp(x, Eigen::Vector2d(0, h))) - f(S2::exp(x, Eigen::Vector2d(0, -h)))) / (2 * h));
    if (g.norm() < 1e-8) break;
    const Vec3 y = S2::exp(x, step * g / std::max(1.0, g.norm()));
    if (f(y) > f(x)) {
      x = y;
      step = std::min(0.2, 1.5 * step);
    } else {
      step *= 0.5;
    }
  }
  return x;
}

// The true log-likelihood, and a very low value at the antipode of a mean (no logarithm there).
double true_log_likelihood(const std::vector<Gaussian<S2>>& gs, const Vec3& x) {
  try {
    return product_log_likelihood<S2>(gs, x);
  } catch (const DomainError&) {
    return -1e30;
  }
}

// The true log-likelihood (eq. 12) at every point by the engine's batch kernel (bit for bit the
// point-by-point values). At a point at the antipode of a mean, where Log_mu and so eq. (12) are
// undefined, that Gaussian is evaluated point by point and the point gets -infinity.
std::vector<double> true_log_likelihood_many(const std::vector<Gaussian<S2>>& gs,
                                             std::span<const Vec3> points) {
  constexpr double kUndefined = -std::numeric_limits<double>::infinity();
  std::vector<double> sum(points.size(), 0.0), term(points.size());
  constexpr std::size_t kChunk = 4096;  // the points redone one by one around a cut locus
  for (const Gaussian<S2>& g : gs) {
    for (std::size_t begin = 0; begin < points.size(); begin += kChunk) {
      const std::size_t n = std::min(kChunk, points.size() - begin);
      const std::span<const Vec3> chunk(points.data() + begin, n);
      const std::span<double> out(term.data() + begin, n);
      try {
        log_density_many<S2>(g, chunk, out);
      } catch (const DomainError&) {
        for (std::size_t i = 0; i < n; ++i) {
          try {
            out[i] = g.log_density(chunk[i]);
          } catch (const DomainError&) {
            out[i] = kUndefined;
          }
        }
      }
    }
    for (std::size_t i = 0; i < points.size(); ++i) sum[i] += term[i];
  }
  return sum;
}

// The points of the true log-likelihood's grid (240 x 480) and of its samples (for the colour
// range), normalised in double: the same for every figure, so computed once (the explorer
// rebuilds the figure at every step of a drag).
constexpr int kTrueGridRows = 240;
const std::vector<Vec3>& true_grid_points() {
  static const std::vector<Vec3> points = [] {
    std::vector<Vec3> out;
    for (const Eigen::Vector3f& x : SphereGrid::points(kTrueGridRows))
      out.push_back(x.cast<double>().normalized());
    return out;
  }();
  return points;
}
const std::vector<Vec3>& sample_points() {
  static const std::vector<Vec3> points = fibonacci_sphere();
  return points;
}

// The true log-likelihood on the grid, evaluated once for all its contours; a point without a
// value gets true_log_likelihood's -1e30.
SphereGrid true_grid(const std::vector<Gaussian<S2>>& gs) {
  const std::vector<double> sum = true_log_likelihood_many(gs, true_grid_points());
  std::vector<float> values;
  values.reserve(sum.size());
  for (double v : sum) values.push_back(static_cast<float>(std::max(v, -1e30)));
  return SphereGrid(kTrueGridRows, std::move(values));
}

using Contours = std::vector<std::vector<Eigen::Vector3f>>;

Contours true_contours(const SphereGrid& grid, const std::vector<double>& levels) {
  return grid.contours(std::vector<float>(levels.begin(), levels.end()));
}

struct ProductFigure {
  std::vector<Gaussian<S2>> gaussians;
  Estimate<S2> product;
  Vec3 initial;
  double log_likelihood_at_product = 0;
  SphereSamples samples;
  Eigen::Vector2d range;         // the heatmaps' colour range
  std::vector<double> sigma_levels;  // k of the contour levels L(mu~) - k^2 / 2
  SphereGrid truth;                  // the true log-likelihood (eq. 12) on a grid
  std::vector<Contours> sigma_contours;  // its contours at each of the sigma levels
};

// The colour range: the lowest true log-likelihood on the Gaussians' 1-sigma ellipses, less 8% of
// the span, to the largest over the sphere.
Eigen::Vector2d default_range(const std::vector<Gaussian<S2>>& gs, const SphereSamples& samples,
                              double at_product) {
  double low = std::numeric_limits<double>::infinity();
  for (const Gaussian<S2>& g : gs)
    for (const Eigen::Vector3f& x : sphere_ellipse(g, 1.0))
      low = std::min(low, true_log_likelihood(gs, x.cast<double>().normalized()));
  const double high = std::max(samples.max, at_product);
  return {low - 0.08 * (high - low), high};
}

GaussNewtonOptions gauss_newton_options(const json::Value& p) {
  GaussNewtonOptions gn;
  if (const json::Value* v = p.find("max_iterations")) gn.max_iterations = read_integer_in(*v, 1, 100000);
  return gn;
}

ProductFigure compute(const json::Value& p) {
  std::vector<Gaussian<S2>> gs = read_gaussians(p["gaussians"]);
  ProductOptions<S2> options;
  options.gauss_newton = gauss_newton_options(p);
  const Vec3 initial = p.contains("initial") ? read_sphere_point(p["initial"]) : gs[0].mean();
  options.initial = initial;
  Estimate<S2> est = product<S2>(gs, options);
  const double at_mode = product_log_likelihood<S2>(gs, est.gaussian.mean());
  SphereSamples samples =
      summarise_samples(sample_points(), true_log_likelihood_many(gs, sample_points()));
  Eigen::Vector2d range = default_range(gs, samples, at_mode);
  if (p.contains("heatmap_range")) {
    range = read_vector(p["heatmap_range"], 2);
    if (!(range[0] < range[1]))
      throw json::TypeError(p["heatmap_range"].path() + ": expected [low, high] with low < high");
  }
  // Contour levels L(mu~) - k^2 / 2 inside the colour range, whose ellipses stay well inside a
  // hemisphere (k sigma~ < 2 rad).
  const int count = p.contains("contours") ? read_integer_in(p["contours"], 0, 12) : 6;
  const double widest = std::sqrt(symmetric_eigen<2>(est.gaussian.covariance()).values.maxCoeff());
  std::vector<double> ks;
  for (int k = 1; k <= count; ++k)
    if (at_mode - 0.5 * k * k > range[0] && k * widest < 2.0) ks.push_back(k);
  SphereGrid truth = true_grid(gs);
  std::vector<Contours> sigma_contours;
  for (double k : ks) sigma_contours.push_back(true_contours(truth, {at_mode - 0.5 * k * k}));
  return {std::move(gs), std::move(est), initial, at_mode, samples, range, std::move(ks),
          std::move(truth), std::move(sigma_contours)};
}

// The Gaussians as black ellipses on their tangent planes. Returns a note for each one on the far
// side of the sphere, which the picture cannot show.
std::vector<std::string> draw_gaussians(render::Scene& scene, const std::vector<Gaussian<S2>>& gs, double sigma) {
  std::vector<std::string> far_side;
  for (std::size_t i = 0; i < gs.size(); ++i) {
    const std::string name = "μ_" + std::to_string(i + 1);
    scene.polylines.push_back(polyline(tangent_ellipse(gs[i], sigma), palette::black, 4.0f,
                                       false, true));
    scene.markers.push_back(marker(gs[i].mean(), palette::black, 12.0f));
    scene.labels.push_back(label(name, gs[i].mean(), style::kLabelSize));
    scene.labels.back().halo = palette::white;
    if (gs[i].mean().dot(scene.camera.eye() - gs[i].mean()) < 0.0) far_side.push_back(name + " is on the far side");
  }
  return far_side;
}

render::Heatmap heatmap(render::SphereField field, const Eigen::Vector2d& range) {
  render::Heatmap h;
  h.field = std::move(field);
  h.colormap = render::Colormap::paper;
  h.low = static_cast<float>(range[0]);
  h.high = static_cast<float>(range[1]);
  h.colorbar = true;
  h.colorbar_label = "log-likelihood";
  return h;
}

void draw_contours(render::Scene& scene, const ProductFigure& f) {
  for (const Contours& lines : f.sigma_contours)
    for (const std::vector<Eigen::Vector3f>& line : lines)
      scene.polylines.push_back(polyline(line, kTrueContour, 2.0f));
  for (double k : f.sigma_levels) {
    render::Polyline l = polyline(sphere_ellipse(f.product.gaussian, k), kApproximationContour, 2.5f, true, true);
    l.dash_length = 0.035f;
    l.gap_length = 0.025f;
    scene.polylines.push_back(std::move(l));
  }
}

// How far the true contour at each level is from the approximation's ellipse there: for every
// point of the true contour within 2 rad of mu~, the angle to the nearest point of the ellipse
// (the one of largest dot product with it).
json::Value contour_departures(const ProductFigure& f) {
  json::Value out;
  for (std::size_t i = 0; i < f.sigma_levels.size(); ++i) {
    const double k = f.sigma_levels[i];
    const double level = f.log_likelihood_at_product - 0.5 * k * k;
    const std::vector<Eigen::Vector3f> samples = sphere_ellipse(f.product.gaussian, k, 720);
    Eigen::Matrix3Xd ellipse(3, static_cast<Eigen::Index>(samples.size()));
    for (Eigen::Index j = 0; j < ellipse.cols(); ++j)
      ellipse.col(j) = samples[static_cast<std::size_t>(j)].cast<double>().normalized();
    double largest = 0.0;
    Eigen::Index nearest = 0;  // for the previous point of the contour
    for (const std::vector<Eigen::Vector3f>& line : f.sigma_contours[i])
      for (const Eigen::Vector3f& x : line) {
        const Vec3 p = x.cast<double>().normalized();
        if (S2::distance(p, f.product.gaussian.mean()) > 2.0) continue;
        // A point as close to the ellipse point nearest to its neighbour as the largest so far
        // cannot raise it: most of the contour is skipped without searching the whole ellipse.
        if (S2::distance(p, ellipse.col(nearest)) <= largest) continue;
        (p.transpose() * ellipse).maxCoeff(&nearest);
        largest = std::max(largest, S2::distance(p, ellipse.col(nearest)));
      }
    json::Value e;
    e.set("k", k);
    e.set("level", level);
    e.set("largest_distance_rad", largest);
    out.push_back(std::move(e));
  }
  return out;
}

// The two panels: true log-likelihood (left) and the approximation (right). `far_side` gets the
// notes for Gaussians the picture cannot show.
Figure product_panels(const json::Value& config, const ProductFigure& f, const std::string& title,
                      const std::string& caption, std::vector<std::string>& far_side) {
  const json::Value& p = config["parameters"];
  const double sigma = p.contains("ellipse_sigma") ? read_number_in(p["ellipse_sigma"], 0.1, 3.0) : 1.0;
  const Gaussian<S2>& mode = f.product.gaussian;

  std::vector<Vec3> focus{mode.mean()};
  render::Scene left = make_panel(config, figure_title(config, title), focus);
  style::add_heading(left, "true log-likelihood, " + style::eq(12), 512.0f);
  render::SphereField truth;
  truth.combine = render::FieldCombine::sum;
  for (const Gaussian<S2>& g : f.gaussians) truth.terms.push_back(field_term(g, g.log_normalizer()));
  left.sphere.heatmap = heatmap(std::move(truth), f.range);
  left.sphere.heatmap->colorbar = false;
  draw_contours(left, f);
  far_side = draw_gaussians(left, f.gaussians, sigma);
  left.markers.push_back(marker(mode.mean(), palette::white, 14.0f, render::MarkerShape::cross));

  render::Scene right = make_panel(config, "", focus);
  style::add_heading(right, "single-Gaussian approximation N(μ̃, Σ̃), " + style::eqs(13, 15), 512.0f);
  render::SphereField approx;
  approx.terms.push_back(field_term(mode, f.log_likelihood_at_product));
  right.sphere.heatmap = heatmap(std::move(approx), f.range);
  draw_contours(right, f);
  draw_gaussians(right, f.gaussians, sigma);
  right.markers.push_back(marker(mode.mean(), palette::white, 14.0f, render::MarkerShape::cross));
  right.labels.push_back(label("μ̃", mode.mean(), style::kLabelSize));
  right.labels.back().halo = palette::white;

  Figure fig = make_figure(config, {std::move(left), std::move(right)}, caption);
  fig.aspect = 2.0;
  json::Value gaussians;
  for (const Gaussian<S2>& g : f.gaussians) gaussians.push_back(to_json(g));
  fig.numbers.set("gaussians", std::move(gaussians));
  json::Value prod = to_json(mode);
  prod.set("initial", to_json(f.initial));
  prod.set("report", to_json(f.product.report));
  prod.set("log_likelihood_at_mean", f.log_likelihood_at_product);
  prod.set("stationary_point", stationary_kind(hessian_eigenvalues(f.gaussians, mode.mean())));
  fig.numbers.set("product", std::move(prod));
  json::Value truth_numbers;
  truth_numbers.set("sphere_min", f.samples.min);
  truth_numbers.set("sphere_max", f.samples.max);
  truth_numbers.set("sphere_argmax", to_json(f.samples.argmax));
  truth_numbers.set("sphere_median", f.samples.median);
  truth_numbers.set("samples", f.samples.count);
  fig.numbers.set("true_log_likelihood", std::move(truth_numbers));
  fig.numbers.set("heatmap_range", to_json(f.range));
  fig.numbers.set("approximation", "L(mu~) - 1/2 Log_mu~(x)^T Sigma~^-1 Log_mu~(x)");
  json::Value contours;
  contours.set("levels", "L(mu~) - k^2/2: the approximation's k-sigma ellipses (dashed white), the "
                         "true log-likelihood's contours at the same levels (solid black)");
  contours.set("departures", contour_departures(f));
  fig.numbers.set("contours", std::move(contours));
  record_convergence(fig, "product", "the product of the two Gaussians, from the scene's initial point (" +
                     style::eqs(12, 15) + ")", {f.product.report});
  return fig;
}

}  // namespace

Figure build_fig3a(const json::Value& config) {
  const ProductFigure f = compute(config["parameters"]);
  std::vector<std::string> notes;
  Figure fig = product_panels(config, f, "the product of two Gaussians on S², one mode",
                              "Log-likelihood of the product of two Gaussians on S^2: true (eq. 12, left) "
                              "and single-Gaussian approximation (right); one mode.", notes);
  notes.insert(notes.begin(), "contours at L(μ̃) − k²/2, k = 1, 2, …: solid the true log-likelihood, "
                              "dashed the approximation (its k-σ ellipses)");
  style::add_notes(fig.panels[0], notes);
  fig.convergence.back().note =
      "the product's Gauss-Newton converges linearly, not quadratically: its weights, the transported precisions, "
      "are the curvature of " + style::eq(12) + " only along the geodesics from the means, so each step leaves a "
      "fraction of the error, and it takes a few more than 5 steps to |Δ| < 10⁻⁶, more to 10⁻¹⁰";
  frame_panels(fig, {0, 1});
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
void run_from_start(const json::Value& p, const ProductFigure& f, const Vec3& start, render::Scene& left,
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
  for (const Vec3& x : found.saddles) {
    if (!saddle_list.is_null() && S2::distance(x, vec3_of(saddle_list.as_array().back()["point"])) < 1e-6) continue;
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

Figure build_fig3b(const json::Value& config) {
  const json::Value& p = config["parameters"];
  const ProductFigure f = compute(p);
  std::vector<std::string> far_side;
  Figure fig = product_panels(config, f, "the product of two Gaussians on S², two modes and a saddle",
                              "Log-likelihood of the product of two Gaussians on S^2 with several "
                              "modes and a saddle point; Gauss-Newton from several starts.", far_side);
  StartsFound found;
  for (const json::Value& s : p["starts"].as_array())
    run_from_start(p, f, read_sphere_point(s), fig.panels[0], found);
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
  frame_panels(fig, {0, 1});
  return fig;
}

}  // namespace riemlab::figures
