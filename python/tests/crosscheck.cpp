// riemlab_python_crosscheck: C++ results for the Python tests to equal bit for bit
// (python/tests/test_bit_identical.py).
//
// Prints one JSON object: for each case, the inputs (made here from fixed seeds) and what the
// engine computes from them, called as a C++ user calls it. Numbers are written in the shortest
// form that reads back to the same double (engine/io/json_write.cpp), and Python's json module
// reads them back exactly, so the test can compare with ==.
#include <cstdio>
#include <random>
#include <vector>

#include "scenes/figures/numbers_json.hpp"
#include "engine/io/json.hpp"
#include "engine/riemlab.hpp"

namespace {

using namespace riemlab;
using R1xS2 = Product<R1, S2>;
using R3xS3 = Product<R3, S3>;

// Vectors as arrays, matrices as rows, a Gaussian as {"mean", "covariance"}: as the figures write them.
using figures::to_json;

// A Gaussian of the run-time engine, the same way.
json::Value to_json(const Gaussian<Manifold>& g) {
  json::Value out;
  out.set("mean", to_json(g.mean()));
  out.set("covariance", to_json(g.covariance()));
  return out;
}

template <class V>
json::Value rows(const std::vector<V>& v) {
  json::Value out = json::Value::Array{};
  for (const V& x : v) out.push_back(to_json(x));
  return out;
}

json::Value numbers(const std::vector<double>& v) {
  json::Value out = json::Value::Array{};
  for (double x : v) out.push_back(x);
  return out;
}

json::Value report(const ConvergenceReport& r) {
  json::Value out;
  out.set("iterations", r.iterations);
  out.set("final_step", r.final_step);
  out.set("converged", r.converged);
  return out;
}

template <class M>
json::Value estimate(const Estimate<M>& e) {
  json::Value out = to_json(e.gaussian);
  out.set("report", report(e.report));
  return out;
}

template <class M>
json::Value gmm(const Gmm<M>& g) {
  json::Value out;
  out.set("priors", numbers(g.priors()));
  json::Value components = json::Value::Array{};
  for (const Gaussian<M>& c : g.components()) components.push_back(to_json(c));
  out.set("components", std::move(components));
  return out;
}

std::vector<S2::Point> sphere_points(std::size_t n, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::vector<S2::Point> out(n);
  for (S2::Point& p : out) {
    do p = S2::Point(normal(rng), normal(rng), normal(rng));
    while (p.norm() < 1e-3);
    p.normalize();
  }
  return out;
}

json::Value s2_maps(std::mt19937_64& rng) {
  const S2::Point g = S2::Point(-0.6, 0.2, 0.5).normalized();
  const std::vector<S2::Point> x = sphere_points(10000, rng);  // more than one task of 4096
  std::normal_distribution<double> normal;
  std::vector<S2::Tangent> v(10000);
  for (S2::Tangent& t : v) t = S2::Tangent(2.0 * normal(rng), 2.0 * normal(rng));
  std::vector<S2::Tangent> logs(x.size());
  std::vector<S2::Point> exps(v.size());
  log_many<S2>(g, x, logs);
  exp_many<S2>(g, v, exps);
  std::vector<double> distances;
  for (const S2::Point& p : x) distances.push_back(S2::distance(g, p));
  const S2::Point h = x[0];
  std::vector<S2::Point> moved;
  for (std::size_t i = 0; i < 50; ++i) moved.push_back(S2::action(g, h, x[i]));
  json::Value out;
  out.set("g", to_json(g));
  out.set("x", rows(x));
  out.set("v", rows(v));
  out.set("log", rows(logs));
  out.set("exp", rows(exps));
  out.set("distance", numbers(distances));
  out.set("h", to_json(h));
  out.set("action", rows(moved));
  out.set("transport", to_json(S2::transport(g, h)));
  return out;
}

json::Value s2_gaussian(std::mt19937_64& rng) {
  Eigen::Matrix2d sigma;
  sigma << 0.09, 0.024, 0.024, 0.04;
  const Gaussian<S2> g(S2::Point(0.3, -0.5, 0.8).normalized(), sigma);
  const std::vector<S2::Point> x = sphere_points(20000, rng);
  std::vector<double> logpdf(x.size());
  log_density_many<S2>(g, x, logpdf);
  std::vector<double> pdf;
  for (const S2::Point& p : x) pdf.push_back(g.density(p));
  std::mt19937_64 sampler(42);
  std::vector<S2::Point> samples;
  for (int i = 0; i < 1000; ++i) samples.push_back(g.sample(sampler));
  std::uniform_real_distribution<double> uniform(0.05, 1.0);
  std::vector<double> weights(samples.size());
  for (double& w : weights) w = uniform(rng);
  json::Value out;
  out.set("gaussian", to_json(g));
  out.set("x", rows(x));
  out.set("logpdf", numbers(logpdf));
  out.set("pdf", numbers(pdf));
  out.set("samples_seed_42", rows(samples));
  out.set("weights", numbers(weights));
  out.set("mle_weighted", estimate(mle<S2>(samples, weights)));
  MleOptions<S2> shrunk;
  shrunk.regularization = Regularization::shrinkage(1e-3);
  out.set("mle_shrinkage", estimate(mle<S2>(samples, {}, shrunk)));
  return out;
}

json::Value s2_products() {
  Eigen::Matrix2d a, b, c;
  a << 0.05, 0.01, 0.01, 0.02;
  b << 0.03, -0.012, -0.012, 0.06;
  c << 0.2, 0.05, 0.05, 0.1;
  const std::vector<Gaussian<S2>> g = {{S2::Point(0.2, 0.3, 0.9).normalized(), a},
                                       {S2::Point(0.7, -0.2, 0.6).normalized(), b},
                                       {S2::Point(-0.4, 0.5, 0.7).normalized(), c}};
  json::Value out;
  json::Value list = json::Value::Array{};
  for (const auto& x : g) list.push_back(to_json(x));
  out.set("gaussians", std::move(list));
  out.set("product2", estimate(product<S2>(std::vector<Gaussian<S2>>{g[0], g[1]})));
  out.set("product3", estimate(product<S2>(g)));
  ProductOptions<S2> no_transport;
  no_transport.parallel_transport = false;
  out.set("product3_without_transport", estimate(product<S2>(g, no_transport)));
  return out;
}

json::Value r1xs2_conditioning() {
  R1xS2::Point mean;
  mean << 0.0, S2::Point(0.72, 0.0, 0.69).normalized();
  Eigen::Matrix3d sigma;
  sigma << 1.0, 0.15, 0.55, 0.15, 0.08, 0.06, 0.55, 0.06, 0.36;
  const Gaussian<R1xS2> joint(mean, sigma);
  std::vector<double> t;
  for (int i = 0; i < 25; ++i) t.push_back(-1.6 + 3.2 * i / 24.0);
  json::Value out;
  out.set("joint", to_json(joint));
  out.set("t", numbers(t));
  for (const bool transport : {true, false}) {
    ConditionOptions options;
    options.parallel_transport = transport;
    options.gauss_newton.throw_if_not_converged = false;
    const Conditioner<R1xS2, 0> conditioner(joint, options);
    json::Value results = json::Value::Array{};
    for (double ti : t) {
      try {
        results.push_back(estimate(conditioner(Eigen::Matrix<double, 1, 1>(ti))));
      } catch (const ConvergenceError& e) {
        json::Value failed;
        failed.set("error", std::string(e.what()));
        results.push_back(std::move(failed));
      }
    }
    out.set(transport ? "with_transport" : "without_transport", std::move(results));
  }
  out.set("marginal_1", to_json(marginal<1>(joint)));
  return out;
}

json::Value r3xs3_maps(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  std::vector<R3xS3::Point> g, x;
  for (int i = 0; i < 200; ++i) {
    R3xS3::Point p, q;
    p << normal(rng), normal(rng), normal(rng), Eigen::Vector4d(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    q << normal(rng), normal(rng), normal(rng), Eigen::Vector4d(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    g.push_back(p);
    x.push_back(q);
  }
  std::vector<R3xS3::Tangent> logs;
  for (std::size_t i = 0; i < g.size(); ++i) logs.push_back(R3xS3::log(g[i], x[i]));
  std::vector<R3xS3::Tangent> at_first(x.size());
  log_many<R3xS3>(g[0], x, at_first);
  Eigen::Matrix<double, 6, 6> sigma = Eigen::Matrix<double, 6, 6>::Identity() * 0.05;
  sigma(0, 3) = sigma(3, 0) = 0.02;
  const Gaussian<R3xS3> gauss(g[0], sigma);
  std::mt19937_64 sampler(7);
  std::vector<R3xS3::Point> samples;
  for (int i = 0; i < 300; ++i) samples.push_back(gauss.sample(sampler));
  json::Value out;
  out.set("g", rows(g));
  out.set("x", rows(x));
  out.set("log_pairs", rows(logs));
  out.set("log_at_first", rows(at_first));
  out.set("transport_0_1", to_json(R3xS3::transport(g[0], g[1])));
  out.set("gaussian", to_json(gauss));
  out.set("samples_seed_7", rows(samples));
  out.set("mle", estimate(mle<R3xS3>(samples)));
  out.set("condition_on_0", estimate(condition<0>(gauss, R3::Point(x[1].head<3>()))));
  return out;
}

json::Value mixtures() {
  const toy::ToyExample toy = toy::make_toy_example();
  const std::vector<R1xS2::Point>& data = toy.local_data[0];
  std::mt19937_64 rng(11);
  const Gmm<R1xS2> kmeans = init_kmeans<R1xS2>(data, 3, rng, Regularization::shrinkage(1e-3));
  const EmFit<R1xS2> fit = fit_em<R1xS2>(data, kmeans);
  std::vector<double> h;
  for (const auto& x : data) {
    const std::vector<double> r = fit.gmm.responsibilities(x);
    h.insert(h.end(), r.begin(), r.end());
  }
  std::vector<double> logpdf;
  for (const auto& x : data) logpdf.push_back(fit.gmm.log_density(x));
  const Gmr<R1xS2, 0> gmr(fit.gmm);
  std::vector<R1::Point> t;
  for (int s = 0; s < 50; ++s) t.push_back(R1::Point::Constant(2.0 * s / 49));
  json::Value predictions = json::Value::Array{};
  for (const auto& r : gmr(t)) {
    json::Value p = to_json(r.gaussian);
    p.set("responsibilities", numbers(r.responsibilities));
    p.set("report", report(r.mean_report));
    predictions.push_back(std::move(p));
  }
  json::Value out;
  out.set("kmeans_seed_11", gmm(kmeans));
  out.set("em", gmm(fit.gmm));
  out.set("em_trace", numbers(fit.report.average_log_likelihood));
  out.set("em_steps", fit.report.steps);
  out.set("responsibilities", numbers(h));
  out.set("logpdf", numbers(logpdf));
  out.set("gmr_t", rows(t));
  out.set("gmr", std::move(predictions));
  return out;
}

// The columns of a matrix (a batch of points of a run-time manifold) as rows.
json::Value columns(const Eigen::MatrixXd& m) {
  json::Value out = json::Value::Array{};
  for (Eigen::Index j = 0; j < m.cols(); ++j) out.push_back(to_json(Eigen::VectorXd(m.col(j))));
  return out;
}

// A product no compile-time type names, on the run-time engine as a C++ user calls it:
// sampling, MLE, conditioning on [0] and on [0, 2], k-means++ and EM, GMR on [0].
json::Value r1xr3xs3(std::mt19937_64& rng) {
  const Manifold m = Manifold::parse("R1xR3xS3");
  std::normal_distribution<double> normal;
  Eigen::VectorXd mean(8);
  mean << 0.5, 0.1, -0.2, 0.3, Eigen::Vector4d(0.9, 0.1, -0.3, 0.2).normalized();
  Eigen::MatrixXd a(7, 7);
  for (double& x : a.reshaped()) x = normal(rng);
  const Eigen::MatrixXd sigma = 0.05 * (a * a.transpose() / 7.0 + 0.2 * Eigen::MatrixXd::Identity(7, 7));
  const Gaussian<Manifold> g(m, mean, sigma);
  std::mt19937_64 sampler(5);
  Eigen::MatrixXd samples(8, 300);
  for (Eigen::Index j = 0; j < samples.cols(); ++j) samples.col(j) = g.sample(sampler);
  Eigen::MatrixXd t(1, 10), time_and_rotation(5, 10);
  for (int j = 0; j < 10; ++j) t(0, j) = samples(0, j);
  time_and_rotation << samples.topLeftCorner(1, 10), samples.bottomLeftCorner(4, 10);
  json::Value on_0 = json::Value::Array{}, on_0_2 = json::Value::Array{};
  const int first[] = {0}, first_and_last[] = {0, 2};
  const Conditioner<Manifold> c0(g, first), c02(g, first_and_last);
  for (int j = 0; j < 10; ++j) {
    on_0.push_back(estimate(c0(t.col(j))));
    on_0_2.push_back(estimate(c02(time_and_rotation.col(j))));
  }
  std::mt19937_64 seeding(3);
  const Gmm<Manifold> kmeans = init_kmeans(m, samples, 2, seeding, Regularization::shrinkage(1e-3));
  const EmFit<Manifold> fit = fit_em(samples, kmeans);
  json::Value predictions = json::Value::Array{};
  for (const auto& r : Gmr<Manifold>(fit.gmm, first).batch(t)) {
    json::Value p = to_json(r.gaussian);
    p.set("responsibilities", numbers(r.responsibilities));
    p.set("report", report(r.mean_report));
    predictions.push_back(std::move(p));
  }
  json::Value out;
  out.set("gaussian", to_json(g));
  out.set("samples_seed_5", columns(samples));
  out.set("mle", estimate(mle(m, samples)));
  out.set("t", columns(t));
  out.set("time_and_rotation", columns(time_and_rotation));
  out.set("condition_on_0", std::move(on_0));
  out.set("condition_on_0_2", std::move(on_0_2));
  out.set("kmeans_seed_3", gmm(kmeans));
  out.set("em", gmm(fit.gmm));
  out.set("em_trace", numbers(fit.report.average_log_likelihood));
  out.set("gmr_on_0", std::move(predictions));
  return out;
}

}  // namespace

int main() {
  std::mt19937_64 rng(20170101);
  json::Value out;
  out.set("s2_maps", s2_maps(rng));
  out.set("s2_gaussian", s2_gaussian(rng));
  out.set("s2_products", s2_products());
  out.set("r1xs2_conditioning", r1xs2_conditioning());
  out.set("r3xs3", r3xs3_maps(rng));
  out.set("mixtures", mixtures());
  out.set("r1xr3xs3", r1xr3xs3(rng));
  const std::string text = json::dump(out, -1);
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fputc('\n', stdout);
  return 0;
}
