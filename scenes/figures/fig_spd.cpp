// spd_gmr, beyond the paper (docs/conventions.md, "SPD matrices"): GMR with an output on the
// manifold of 2 x 2 symmetric positive definite matrices under the affine-invariant metric (as
// Jaquier and Calinon's GMR on SPD manifolds, and pbdlib's demo of it). Demonstrations of a
// stiffness-like profile t -> S(t) in SPD(2) are fitted by a GMM on R x SPD(2) (EM from a
// time-based initialisation, Sec. III-C); GMR (eqs. 19-25) gives N(S | t), whose mean is drawn as
// ellipses along time over the demonstrations' ellipses, with the profile the data were drawn
// from for reference.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "scenes/figures/canvas.hpp"
#include "scenes/figures/config_reader.hpp"
#include "scenes/figures/figure_style.hpp"
#include "scenes/figures/figures.hpp"
#include "scenes/figures/numbers_json.hpp"
#include "scenes/figures/panel.hpp"
#include "scenes/figures/sphere_drawing.hpp"
#include "engine/linalg/symmetric_eigen.hpp"
#include "engine/linalg/symmetric_function.hpp"
#include "engine/mixture/em.hpp"
#include "engine/mixture/gmr.hpp"
#include "engine/mixture/time_based_init.hpp"
#include "render/ticks.hpp"

namespace riemlab::figures {
namespace {

using Mat2 = Eigen::Matrix2d;

// The profile the demonstrations follow: eigenvalues from `from` to `to` (geometrically) and the
// major axis turning by `turn_deg` over t in [0, 1]; each demonstration scales the eigenvalues by
// exp(noise N(0, 1)) and turns by noise_deg N(0, 1), smoothly in t.
struct Profile {
  Eigen::Vector2d from, to;
  double turn = 0.0;  // radians over [0, 1]
};

Mat2 profile_at(const Profile& p, double t, double scale_1, double scale_2, double extra_turn) {
  const double l1 = p.from[0] * std::pow(p.to[0] / p.from[0], t) * scale_1;
  const double l2 = p.from[1] * std::pow(p.to[1] / p.from[1], t) * scale_2;
  const double a = p.turn * t + extra_turn;
  Mat2 r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r * Eigen::Vector2d(l1, l2).asDiagonal() * r.transpose();
}

Profile read_profile(const json::Value& j) {
  const std::vector<double> from = j["eigenvalues_from"].numbers(2), to = j["eigenvalues_to"].numbers(2);
  Profile p{{from[0], from[1]}, {to[0], to[1]}, read_number_in(j["turn_deg"], -360.0, 360.0) * M_PI / 180.0};
  for (double v : {from[0], from[1], to[0], to[1]})
    if (!(v >= 1e-3 && v <= 1e3))
      throw json::TypeError(j.path() + ": eigenvalues in [0.001, 1000], got " + style::number(v, 4));
  return p;
}

struct Data {
  Eigen::MatrixXd points;              // 5 x N: t and the 4 entries of S, row-major
  std::vector<std::vector<Mat2>> demos;  // per demonstration, at the sample times
  std::vector<double> times;
};

Data demonstrate(const json::Value& j, const Profile& profile) {
  const int count = read_integer_in(j["count"], 1, 50);
  const int samples = read_integer_in(j["samples"], 3, 200);
  const double noise = read_number_in(j["noise"], 0.0, 1.0);
  std::mt19937_64 rng(static_cast<std::uint64_t>(read_integer_in(j["seed"], 0, 1'000'000)));
  std::normal_distribution<double> normal;
  Data d;
  d.points.resize(5, count * samples);
  for (int i = 0; i < samples; ++i) d.times.push_back(static_cast<double>(i) / (samples - 1));
  for (int k = 0; k < count; ++k) {
    const double s1 = noise * normal(rng), s2 = noise * normal(rng), turn = 0.5 * noise * normal(rng);
    d.demos.emplace_back();
    for (int i = 0; i < samples; ++i) {
      const double t = d.times[i];
      // A smooth per-demonstration variation: strongest mid-way, as demonstrations part and meet.
      const double w = std::sin(M_PI * t);
      const Mat2 s = profile_at(profile, t, std::exp(s1 * w), std::exp(s2 * w), turn * w);
      d.demos.back().push_back(s);
      d.points.col(k * samples + i) << t, s(0, 0), s(0, 1), s(1, 0), s(1, 1);
    }
  }
  return d;
}

Mat2 matrix_of(const Eigen::VectorXd& ambient) {
  Mat2 s;
  s << ambient[0], ambient[1], ambient[2], ambient[3];
  return s;
}

// The ellipse {c + scale S^1/2 u : |u| = 1}, in design pixels (y down).
std::vector<Eigen::Vector2d> ellipse(const Mat2& s, const Eigen::Vector2d& c, double scale) {
  const Mat2 root =
      spectral_function(symmetric_eigen(Mat2(s)), [](double l) { return std::sqrt(std::max(l, 0.0)); });
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < 64; ++i) {
    const double a = 2.0 * M_PI * i / 64;
    const Eigen::Vector2d p = root * Eigen::Vector2d(std::cos(a), std::sin(a));
    out.emplace_back(c.x() + scale * p.x(), c.y() - scale * p.y());
  }
  return out;
}

// The largest eigenvalue over the data: the ellipses' common scale.
double largest_axis(const Data& d) {
  double most = 0.0;
  for (const auto& demo : d.demos)
    for (const Mat2& s : demo) most = std::max(most, symmetric_eigen(Mat2(s)).values.maxCoeff());
  return std::sqrt(most);
}

// spd_gmr: {"profile": {"eigenvalues_from", "eigenvalues_to": [2], "turn_deg"},
// "demonstrations": {"count", "samples", "noise", "seed"}, "components": 1-12, "steps": 2-60}.
// The demonstrations and their GMM depend on the file alone: computed when it is read.
struct SpdGmrParameters final : FigureParametersOf<SpdGmrParameters> {
  FigureHeader header;
  Profile profile;
  std::shared_ptr<const Data> demonstrations;
  int components = 1;
  std::shared_ptr<const EmFit<Manifold>> em;
  int steps = 2;

  Figure build() const override;
  void visit(ParameterVisitor& v) override {
    v.scalar(parameter_path("components"), components);
    v.scalar(parameter_path("steps"), steps);
  }
};

}  // namespace

std::unique_ptr<FigureParameters> read_spd_gmr(const json::Value& config) {
  const json::Value& p = config["parameters"];
  auto out = std::make_unique<SpdGmrParameters>();
  out->header = read_header(config);
  out->profile = read_profile(p["profile"]);
  out->demonstrations = std::make_shared<const Data>(demonstrate(p["demonstrations"], out->profile));
  const Eigen::MatrixXd& points = out->demonstrations->points;
  const Manifold& m = Manifold::parse("R1xSPD2");
  out->components = read_integer_in(p["components"], 1, 12);
  out->em = std::make_shared<const EmFit<Manifold>>(fit_em(points, init_time_based(m, points, 0, out->components)));
  out->steps = read_integer_in(p["steps"], 2, 60);
  return out;
}

namespace {

// GMR at one of the drawn times, with the profile there and the demonstrations' samples nearest.
struct SpdStep {
  double t;
  Mat2 mean, truth;
  std::vector<Mat2> demos;
};

struct SpdPredictions {
  std::vector<SpdStep> at;
  std::vector<ConvergenceReport> reports;
  json::Value numbers;
  double most_off_profile = 0.0;  // the largest distance from E[S | t] to the profile
};

// GMR at `steps` times evenly over [0, 1] (eqs. 19-25).
SpdPredictions predict_spd_steps(const Gmr<Manifold>& gmr, const Profile& profile, const Data& data,
                                 int steps) {
  SpdPredictions out;
  const Manifold& spd = Manifold::parse("SPD2");
  for (int i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) / std::max(steps - 1, 1);
    const GmrResult<Manifold> g = gmr(Eigen::Matrix<double, 1, 1>(t));
    SpdStep s{t, matrix_of(g.gaussian.mean()), profile_at(profile, t, 1.0, 1.0, 0.0), {}};
    const std::size_t sample = static_cast<std::size_t>(std::lround(t * static_cast<double>(data.times.size() - 1)));
    for (const auto& demo : data.demos) s.demos.push_back(demo[sample]);
    const double off = spd.log(g.gaussian.mean(), Eigen::Map<const Eigen::Vector4d>(s.truth.data())).norm();
    out.most_off_profile = std::max(out.most_off_profile, off);
    out.reports.push_back(g.mean_report);
    json::Value e;
    e.set("t", t);
    e.set("mean", to_json(Eigen::Matrix2d(s.mean)));
    e.set("covariance", to_json(g.gaussian.covariance()));
    e.set("distance_to_profile", off);
    e.set("report", to_json(g.mean_report));
    out.numbers.push_back(std::move(e));
    out.at.push_back(std::move(s));
  }
  return out;
}

// The affine-invariant distance from E[S | t] to the profile over t, a chart (render::Chart, as a
// scene file's) whose plot spans chart_top to the time axis at axis_y, from x = left (t = 0) to
// right (t = 1), under the ellipses of the same times.
void draw_spd_distance(Canvas& canvas, const Gmr<Manifold>& gmr, const Profile& profile, double left,
                       double right, double axis_y, double chart_top) {
  const Manifold& spd = Manifold::parse("SPD2");
  render::ChartLine distance;
  distance.color = palette::red;
  distance.width = 3.0f;
  double most = 1e-12;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.01 * i;
    const Eigen::VectorXd mean = gmr(Eigen::Matrix<double, 1, 1>(t)).gaussian.mean();
    const Mat2 truth = profile_at(profile, t, 1.0, 1.0, 0.0);
    const double d = spd.log(mean, Eigen::Map<const Eigen::Vector4d>(truth.data())).norm();
    distance.points.emplace_back(static_cast<float>(t), static_cast<float>(d));
    most = std::max(most, d);
  }
  const render::Ticks ticks = render::round_ticks(0.0, most, 3);
  render::Chart chart;
  chart.x_range = {0.0f, 1.0f};
  chart.y_range = {0.0f, static_cast<float>(std::max(ticks.values.empty() ? most : ticks.values.back(), most))};
  chart.x_ticks = 6;
  chart.y_ticks = 3;
  chart.x_label = "t";
  chart.axis_color = palette::black;
  chart.font_size = style::kSmallestText;
  chart.lines.push_back(std::move(distance));
  canvas.chart(chart, left, chart_top, right, axis_y);
}

}  // namespace

Figure SpdGmrParameters::build() const {
  const Data& data = *demonstrations;
  const EmFit<Manifold>& fit = *em;
  const int k = components;
  const int input[] = {0};
  const Gmr<Manifold> gmr(fit.gmm, input);
  SpdPredictions predicted = predict_spd_steps(gmr, profile, data, steps);
  const std::vector<SpdStep>& at = predicted.at;

  // Two rows of ellipses at those times, the demonstrations over GMR's mean, each with the
  // profile dashed, a time axis under them; each row as tall as its ellipses reach (the
  // vertical half-extent of {S^1/2 u} is sqrt(S_22)).
  constexpr double kWidth = 2048.0, kMaxRadius = 186.0;  // the rows fill the height at 5 steps
  const double reach = (kWidth - 120.0 - 2.0 * kMaxRadius) / std::max(steps - 1, 1);
  const double radius = std::min(0.47 * reach, kMaxRadius);
  const double left = 60.0 + radius, right = kWidth - 60.0 - radius;
  const double spacing = (right - left) / std::max(steps - 1, 1);
  const double scale = radius / largest_axis(data);
  double data_extent = 0.0, gmr_extent = 0.0;
  for (const SpdStep& s : at) {
    for (const Mat2& d : s.demos) data_extent = std::max(data_extent, scale * std::sqrt(d(1, 1)));
    data_extent = std::max(data_extent, scale * std::sqrt(s.truth(1, 1)));
    gmr_extent = std::max({gmr_extent, scale * std::sqrt(s.mean(1, 1)), scale * std::sqrt(s.truth(1, 1))});
  }
  const double data_row = style::kTitleBottom + style::kHeadingPitch + 58.0 + data_extent;
  const double gmr_row = data_row + data_extent + 58.0 + gmr_extent;
  Canvas canvas(kWidth, Canvas::kSize);
  render::Scene& scene = canvas.scene();
  style::add_title(scene, figure_title(header, "GMR on SPD(2): t ↦ N(S | t), S a 2 × 2 SPD matrix"));
  style::add_heading(scene, "affine-invariant metric; each ellipse {S^{1/2} u : |u| = 1} at its time");
  const auto x_of = [&](double t) { return left + t * (right - left); };
  canvas.text("the demonstrations", left - radius, data_row - data_extent - 12, style::kLabelSize,
              style::kSecondaryInk, 0.0, 1.0);
  canvas.text("GMR's mean E[S | t]", left - radius, gmr_row - gmr_extent - 12, style::kLabelSize,
              style::kSecondaryInk, 0.0, 1.0);
  for (const SpdStep& s : at) {
    for (const Mat2& d : s.demos)
      canvas.line(ellipse(d, {x_of(s.t), data_row}, scale), palette::gray, 1.5f, 1, false, true);
    for (double row : {data_row, gmr_row})
      canvas.line(ellipse(s.truth, {x_of(s.t), row}, scale), palette::dark_gray, 2.0f, 2, true, true);
    canvas.line(ellipse(s.mean, {x_of(s.t), gmr_row}, scale), palette::red, 4.0f, 3, false, true);
  }
  // Under the rows, the affine-invariant distance from E[S | t] to the profile over t, on the
  // time axis above the notes.
  const double notes_top = style::add_notes(
      scene, {"gray: the " + std::to_string(data.demos.size()) +
              " demonstrations at each time; red: the GMR mean E[S | t] (" + style::eqs(19, 25) +
              ") of a GMM with K = " + std::to_string(k) +
              " on ℝ × SPD(2); dashed: the profile the demonstrations were drawn about; below: "
              "the distance from E[S | t] to the profile, ‖Log_{E[S | t]}(S(t))‖"},
      kWidth);
  draw_spd_distance(canvas, gmr, profile, left, right, notes_top - 72.0, gmr_row + gmr_extent + 30.0);

  Figure fig = make_figure(header, canvas.take(),
                           "Beyond the paper: GMR with an output on SPD(2) (affine-invariant "
                           "metric), t -> N(S | t) drawn as ellipses along time.");
  fig.aspect = kWidth / Canvas::kSize;
  json::Value em;
  em.set("steps", fit.report.steps);
  em.set("converged", fit.report.converged());
  em.set("summary", fit.report.to_string());
  fig.numbers.set("em", std::move(em));
  fig.numbers.set("gmr", std::move(predicted.numbers));
  fig.numbers.set("max_distance_gmr_mean_to_profile", predicted.most_off_profile);
  fig.numbers.set("ellipse_scale_design_pixels", scale);
  fig.numbers.set("ellipse_spacing_design_pixels", spacing);
  ConvergenceRecord em_record{"EM", "EM of the GMM on R x SPD(2) (M steps)", {fit.report.steps}, {},
                              fit.report.converged() ? 1 : 0, "EM steps are not Gauss-Newton iterations"};
  fig.convergence.push_back(std::move(em_record));
  record_convergence(fig, "GMR", "E[S | t] at every step drawn", predicted.reports);
  return fig;
}

}  // namespace riemlab::figures
