// Fig. 3: the log-likelihood of the product of two Gaussians on S^2 (eq. 12, P = 2) beside that of
// its single-Gaussian approximation N(mu~, Sigma~) (eqs. 13-15, Table II row 2), high red and low
// blue, on two spheres side by side; the Gaussians drawn as black ellipses on their tangent planes.
// (a) one mode. (b) several modes and a saddle point: Gauss-Newton started from several points
// converges to different modes or to the saddle; each start, its path and its end are marked.
//
// The approximation's heatmap is log N(x; mu~, Sigma~) shifted to agree with the true
// log-likelihood at mu~: L~(x) = L(mu~) - 1/2 Log_mu~(x)^T Sigma~^-1 Log_mu~(x). Both panels use
// the same colour range: from the median of the true log-likelihood over the sphere (blue; the
// far half of the sphere is below it) to its maximum (red), or parameters.heatmap_range.
#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>
#include <vector>

#include "app/figures/config_reader.hpp"
#include "app/figures/figures.hpp"
#include "app/figures/numbers_json.hpp"
#include "app/figures/panel.hpp"
#include "app/figures/sphere_drawing.hpp"
#include "engine/gaussian/product.hpp"

namespace riemlab::figures {
namespace {

using Vec3 = Eigen::Vector3d;

std::vector<Gaussian<S2>> read_gaussians(const json::Value& list) {
  std::vector<Gaussian<S2>> out;
  for (const json::Value& g : list.as_array())
    out.emplace_back(read_sphere_point(g["mean"]), Eigen::Matrix2d(read_covariance(g["covariance"], 2)));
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
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(hess).eigenvalues();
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

struct ProductFigure {
  std::vector<Gaussian<S2>> gaussians;
  Estimate<S2> product;
  Vec3 initial;
  double log_likelihood_at_product = 0;
  SphereSamples samples;
};

ProductFigure compute(const json::Value& p) {
  std::vector<Gaussian<S2>> gs = read_gaussians(p["gaussians"]);
  ProductOptions<S2> options;
  const Vec3 initial = p.contains("initial") ? read_sphere_point(p["initial"]) : gs[0].mean();
  options.initial = initial;
  Estimate<S2> est = product<S2>(gs, options);
  const double at_mode = product_log_likelihood<S2>(gs, est.gaussian.mean());
  SphereSamples samples =
      sample_sphere([&](const Vec3& x) { return product_log_likelihood<S2>(gs, x); });
  return {std::move(gs), std::move(est), initial, at_mode, samples};
}

// The Gaussians as black ellipses on their tangent planes; a note for those on the far side of
// the sphere, which the picture cannot show.
void draw_gaussians(render::Scene& scene, const std::vector<Gaussian<S2>>& gs, double sigma) {
  float note_y = 960.0f;
  for (std::size_t i = 0; i < gs.size(); ++i) {
    std::string name = "mu";
    name += std::to_string(i + 1);
    scene.polylines.push_back(polyline(tangent_ellipse(gs[i], sigma), palette::black, 4.0f,
                                       false, true));
    scene.markers.push_back(marker(gs[i].mean(), palette::black, 12.0f));
    scene.labels.push_back(label(name, gs[i].mean(), 24.0f));
    if (gs[i].mean().dot(scene.camera.eye() - gs[i].mean()) < 0.0) {
      scene.labels.push_back(pixel_label(name + " is on the far side", 24.0f, note_y, 22.0f));
      note_y -= 30.0f;
    }
  }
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

// The two panels: true log-likelihood (left) and the approximation (right).
Figure product_panels(const json::Value& config, const ProductFigure& f, const std::string& caption) {
  const json::Value& p = config["parameters"];
  const double sigma = p.contains("ellipse_sigma") ? read_number_in(p["ellipse_sigma"], 0.1, 3.0) : 1.0;
  const Gaussian<S2>& mode = f.product.gaussian;
  Eigen::Vector2d range(f.samples.median, f.samples.max);
  if (p.contains("heatmap_range")) {
    range = read_vector(p["heatmap_range"], 2);
    if (!(range[0] < range[1]))
      throw json::TypeError(p["heatmap_range"].path() + ": expected [low, high] with low < high");
  }

  std::vector<Vec3> focus{mode.mean()};
  render::Scene left = make_panel(config, "true log-likelihood (eq. 12)", focus);
  render::SphereField truth;
  truth.combine = render::FieldCombine::sum;
  for (const Gaussian<S2>& g : f.gaussians) truth.terms.push_back(field_term(g, g.log_normalizer()));
  left.sphere.heatmap = heatmap(std::move(truth), range);
  left.sphere.heatmap->colorbar = false;
  draw_gaussians(left, f.gaussians, sigma);
  left.markers.push_back(marker(mode.mean(), palette::white, 14.0f, render::MarkerShape::cross));

  render::Scene right = make_panel(config, "single-Gaussian approximation", focus);
  render::SphereField approx;
  approx.terms.push_back(field_term(mode, f.log_likelihood_at_product));
  right.sphere.heatmap = heatmap(std::move(approx), range);
  // Room on the right for the colour bar: the sphere a little left of the panel's centre.
  right.camera.target += 0.3 * right.camera.right();
  draw_gaussians(right, f.gaussians, sigma);
  right.polylines.push_back(polyline(tangent_ellipse(mode, sigma), palette::white, 3.0f, true, true));
  right.markers.push_back(marker(mode.mean(), palette::white, 14.0f, render::MarkerShape::cross));

  Figure fig = make_figure(config, {std::move(left), std::move(right)}, caption);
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
  fig.numbers.set("heatmap_range", to_json(range));
  fig.numbers.set("approximation", "L(mu~) - 1/2 Log_mu~(x)^T Sigma~^-1 Log_mu~(x)");
  return fig;
}

}  // namespace

Figure build_fig3a(const json::Value& config) {
  const ProductFigure f = compute(config["parameters"]);
  return product_panels(config, f,
                        "Log-likelihood of the product of two Gaussians on S^2: true (eq. 12, left) "
                        "and single-Gaussian approximation (right); one mode.");
}

Figure build_fig3b(const json::Value& config) {
  const json::Value& p = config["parameters"];
  const ProductFigure f = compute(p);
  Figure fig = product_panels(config, f,
                              "Log-likelihood of the product of two Gaussians on S^2 with several "
                              "modes and a saddle point; Gauss-Newton from several starts.");
  render::Scene& left = fig.panels[0];
  json::Value starts;
  for (const json::Value& s : p["starts"].as_array()) {
    const Vec3 start = read_sphere_point(s);
    ProductOptions<S2> options;
    options.initial = start;
    options.gauss_newton.throw_if_not_converged = false;
    const Estimate<S2> e = product<S2>(f.gaussians, options);
    const std::vector<Vec3> path = gauss_newton_path(f.gaussians, start, options.gauss_newton);
    const Vec3 end = e.gaussian.mean();
    const std::string kind = stationary_kind(hessian_eigenvalues(f.gaussians, end));

    std::vector<Eigen::Vector3f> line;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const std::vector<Eigen::Vector3f> arc = geodesic_arc(path[i], path[i + 1], 16);
      line.insert(line.end(), arc.begin() + (i ? 1 : 0), arc.end());
    }
    left.polylines.push_back(polyline(std::move(line), palette::white, 2.5f));
    left.markers.push_back(marker(start, palette::white, 14.0f, render::MarkerShape::ring));
    left.markers.push_back(marker(end, kind == "mode" ? palette::white : palette::purple, 16.0f,
                                  kind == "mode" ? render::MarkerShape::disc
                                                 : render::MarkerShape::diamond));

    json::Value entry;
    entry.set("start", to_json(start));
    entry.set("converged_to", to_json(end));
    entry.set("kind", kind);
    entry.set("log_likelihood", product_log_likelihood<S2>(f.gaussians, end));
    entry.set("hessian_eigenvalues", to_json(hessian_eigenvalues(f.gaussians, end)));
    entry.set("report", to_json(e.report));
    json::Value iterates;
    for (const Vec3& x : path) iterates.push_back(to_json(x));
    entry.set("path", std::move(iterates));
    starts.push_back(std::move(entry));
  }
  fig.numbers.set("gauss_newton_starts", std::move(starts));
  left.labels.push_back(pixel_label("rings: Gauss-Newton starts", 24.0f, 80.0f, 22.0f));
  left.labels.push_back(pixel_label("discs: modes, diamonds: saddles", 24.0f, 110.0f, 22.0f));
  return fig;
}

}  // namespace riemlab::figures
