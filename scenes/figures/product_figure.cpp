// Fig. 3's model and panels (product_figure.hpp), shared by Fig. 3a and 3b.
#include "scenes/figures/product_figure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "scenes/figures/config_reader.hpp"
#include "scenes/json_fields.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/product_likelihood.hpp"
#include "scenes/figures/product_stationary.hpp"
#include "engine/linalg/symmetric_eigen.hpp"

namespace riemlab::figures::detail {
namespace {

using Vec3 = Eigen::Vector3d;

const render::Color kApproximationContour = render::rgba(1.0f, 1.0f, 1.0f, 0.95f);

// The Gaussians' means and covariances, at least two and at most as many as one heatmap draws.
void read_gaussians(const json::Value& list, ProductParameters& out) {
  for (const json::Value& g : list.as_array()) {
    out.means.push_back(read_sphere_point(g["mean"]));
    out.covariances.emplace_back(scenes::read_covariance(g["covariance"], 2));
  }
  const std::size_t count = out.means.size();
  if (count < 2)
    throw json::TypeError(list.path() + ": a product needs at least two Gaussians, got " +
                          std::to_string(count));
  if (count > static_cast<std::size_t>(render::kMaxFieldTerms))
    throw json::TypeError(list.path() + ": at most " + std::to_string(render::kMaxFieldTerms) +
                          " Gaussians can be drawn as one heatmap");
}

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

// Whether the angle between unit vectors a and b is at most `angle` (whose cosine is
// cos_angle), as S2::distance(a, b) <= angle decides: by the dot product where it is clear by far
// more than rounding, by the distance itself where it is not (the same answer, bit for bit, at a
// fraction of the cost: contour_departures asks it for every point of every contour).
bool within_angle(const Vec3& a, const Vec3& b, double angle, double cos_angle) {
  constexpr double kMargin = 1e-12;
  const double c = a.dot(b);
  if (c > cos_angle + kMargin) return true;
  if (c < cos_angle - kMargin) return false;
  return S2::distance(a, b) <= angle;
}

// From ellipse point j, along the closed ellipse towards points of larger dot product with p, up to
// a local maximum: a point of the ellipse near p, in a few steps from where the contour's previous
// point left off.
Eigen::Index climb(const Eigen::Matrix3Xd& ellipse, const Vec3& p, Eigen::Index j) {
  const Eigen::Index n = ellipse.cols();
  double here = p.dot(ellipse.col(j));
  for (Eigen::Index step = 0; step < n; ++step) {
    const Eigen::Index next = (j + 1) % n, previous = (j + n - 1) % n;
    const double ahead = p.dot(ellipse.col(next)), behind = p.dot(ellipse.col(previous));
    if (ahead > here && ahead >= behind) {
      j = next;
      here = ahead;
    } else if (behind > here) {
      j = previous;
      here = behind;
    } else {
      break;
    }
  }
  return j;
}

// The figure's numbers: the Gaussians, the product and its stationary point, the true
// log-likelihood over the sphere, the colour range, the contours and their departures.
void product_numbers(Figure& fig, const ProductFigure& f) {
  const Gaussian<S2>& mode = f.product.gaussian;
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
}

}  // namespace

// How far the true contour at each level is from the approximation's ellipse there: for every
// point of the true contour within 2 rad of mu~, the angle to the nearest point of the ellipse
// (the one of largest dot product with it).
json::Value contour_departures(const ProductFigure& f) {
  json::Value out;
  const Vec3 mode = f.product.gaussian.mean();
  const double cos_reach = std::cos(2.0);
  for (std::size_t i = 0; i < f.sigma_levels.size(); ++i) {
    const double k = f.sigma_levels[i];
    const double level = f.log_likelihood_at_product - 0.5 * k * k;
    const std::vector<Eigen::Vector3f> samples = sphere_ellipse(f.product.gaussian, k, 720);
    Eigen::Matrix3Xd ellipse(3, static_cast<Eigen::Index>(samples.size()));
    for (Eigen::Index j = 0; j < ellipse.cols(); ++j)
      ellipse.col(j) = samples[static_cast<std::size_t>(j)].cast<double>().normalized();
    double largest = 0.0, cos_largest = 1.0;
    Eigen::Index nearest = 0;  // for the previous point of the contour
    for (const std::vector<Eigen::Vector3f>& line : f.sigma_contours[i])
      for (const Eigen::Vector3f& x : line) {
        const Vec3 p = x.cast<double>().normalized();
        if (!within_angle(p, mode, 2.0, cos_reach)) continue;
        // A point as close to some point of the ellipse as the largest so far cannot raise it:
        // most of the contour is skipped without searching the whole ellipse, by a point found
        // near the one nearest to its neighbour. The others are searched in full.
        nearest = climb(ellipse, p, nearest);
        if (within_angle(p, ellipse.col(nearest), largest, cos_largest)) continue;
        (p.transpose() * ellipse).maxCoeff(&nearest);
        const double d = S2::distance(p, ellipse.col(nearest));
        if (d > largest) {
          largest = d;
          cos_largest = std::cos(largest);
        }
      }
    json::Value e;
    e.set("k", k);
    e.set("level", level);
    e.set("largest_distance_rad", largest);
    out.push_back(std::move(e));
  }
  return out;
}

Contours true_contours(const SphereGrid& grid, const std::vector<double>& levels) {
  return grid.contours(std::vector<float>(levels.begin(), levels.end()));
}

std::vector<Gaussian<S2>> ProductParameters::gaussians() const {
  std::vector<Gaussian<S2>> out;
  for (std::size_t i = 0; i < means.size(); ++i) out.emplace_back(means[i], covariances[i]);
  return out;
}

Vec3 ProductParameters::effective_initial(const std::vector<Gaussian<S2>>& gs) const {
  return has_initial ? initial : gs[0].mean();
}

void ProductParameters::visit(ParameterVisitor& v) {
  for (std::size_t i = 0; i < means.size(); ++i)
    v.gaussian(parameter_path("gaussians", i), means[i], covariances[i]);
  if (has_initial) v.point(parameter_path("initial"), initial);
  for (std::size_t i = 0; i < starts.size(); ++i) v.point(parameter_path("starts", i), starts[i]);
  v.scalar(parameter_path("ellipse_sigma"), ellipse_sigma);
  v.scalar(parameter_path("max_iterations"), max_iterations);
  v.scalar(parameter_path("contours"), contours);
  const std::vector<Gaussian<S2>> gs = gaussians();
  v.product(means, covariances, effective_initial(gs));
}

ProductParameters read_product_parameters(const json::Value& p) {
  ProductParameters out;
  read_gaussians(p["gaussians"], out);
  if (const json::Value* v = p.find("max_iterations")) out.max_iterations = read_integer_in(*v, 1, 100000);
  if (p.contains("initial")) {
    out.initial = read_sphere_point(p["initial"]);
    out.has_initial = true;
  }
  if (p.contains("heatmap_range")) {
    const Eigen::Vector2d range = read_vector(p["heatmap_range"], 2);
    if (!(range[0] < range[1]))
      throw json::TypeError(p["heatmap_range"].path() + ": expected [low, high] with low < high");
    out.heatmap_range = range;
  }
  if (p.contains("contours")) out.contours = read_integer_in(p["contours"], 0, 12);
  if (p.contains("ellipse_sigma")) out.ellipse_sigma = read_number_in(p["ellipse_sigma"], 0.1, 3.0);
  return out;
}

GaussNewtonOptions gauss_newton_options(const ProductParameters& p) {
  GaussNewtonOptions gn;
  gn.max_iterations = p.max_iterations;
  return gn;
}

ProductFigure compute_product_figure(const ProductParameters& p) {
  std::vector<Gaussian<S2>> gs = p.gaussians();
  ProductOptions<S2> options;
  options.gauss_newton = gauss_newton_options(p);
  const Vec3 initial = p.effective_initial(gs);
  options.initial = initial;
  Estimate<S2> est = product<S2>(gs, options);
  const double at_mode = product_log_likelihood<S2>(gs, est.gaussian.mean());
  SphereSamples samples = summarise_samples(sample_points(), true_log_likelihood_at_samples(gs));
  Eigen::Vector2d range = default_range(gs, samples, at_mode);
  if (p.heatmap_range) range = *p.heatmap_range;
  // Contour levels L(mu~) - k^2 / 2 inside the colour range, whose ellipses stay well inside a
  // hemisphere (k sigma~ < 2 rad).
  const int count = p.contours;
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

Figure product_panels(const FigureHeader& header, const ProductParameters& p, const ProductFigure& f,
                      const std::string& title, const std::string& caption,
                      std::vector<std::string>& far_side) {
  const double sigma = p.ellipse_sigma;
  const Gaussian<S2>& mode = f.product.gaussian;

  std::vector<Vec3> focus{mode.mean()};
  render::Scene left = make_panel(header, figure_title(header, title), focus);
  style::add_heading(left, "true log-likelihood, " + style::eq(12), 512.0f);
  render::SphereField truth;
  truth.combine = render::FieldCombine::sum;
  for (const Gaussian<S2>& g : f.gaussians) truth.terms.push_back(field_term(g, g.log_normalizer()));
  left.sphere.heatmap = heatmap(std::move(truth), f.range);
  left.sphere.heatmap->colorbar = false;
  draw_contours(left, f);
  far_side = draw_gaussians(left, f.gaussians, sigma);
  left.markers.push_back(marker(mode.mean(), palette::white, 14.0f, render::MarkerShape::cross));

  render::Scene right = make_panel(header, "", focus);
  style::add_heading(right, "single-Gaussian approximation N(μ̃, Σ̃), " + style::eqs(13, 15), 512.0f);
  render::SphereField approx;
  approx.terms.push_back(field_term(mode, f.log_likelihood_at_product));
  right.sphere.heatmap = heatmap(std::move(approx), f.range);
  draw_contours(right, f);
  draw_gaussians(right, f.gaussians, sigma);
  right.markers.push_back(marker(mode.mean(), palette::white, 14.0f, render::MarkerShape::cross));
  right.labels.push_back(label("μ̃", mode.mean(), style::kLabelSize));
  right.labels.back().halo = palette::white;

  Figure fig = make_figure(header, {std::move(left), std::move(right)}, caption);
  fig.aspect = 2.0;
  product_numbers(fig, f);
  record_convergence(fig, "product", "the product of the two Gaussians, from the scene's initial point (" +
                     style::eqs(12, 15) + ")", {f.product.report});
  return fig;
}

}  // namespace riemlab::figures::detail
