#include "engine/mixture/toy_example.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "engine/errors.hpp"
#include "engine/typed/time_based_init.hpp"

namespace riemlab::toy {

TaskParameters<TimeSphere> frame_at(const S2::Point& origin, const S2::Tangent& direction) {
  if (!(direction.norm() > 0.0) || !direction.allFinite())
    throw DataError("toy frame_at: the direction " + format(direction) + " must be a finite, "
                    "non-zero tangent vector");
  const double theta = std::atan2(direction.y(), direction.x());
  TimeSphere::Matrix a = TimeSphere::Matrix::Identity();
  a.block<2, 2>(1, 1) << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  Point b;
  b << 0.0, origin;
  return TaskParameters<TimeSphere>(a, b);
}

std::vector<TaskParameters<TimeSphere>> start_and_end_frames(const S2::Point& start,
                                                           const S2::Point& end) {
  return {frame_at(start, S2::log(start, end)), frame_at(end, S2::Tangent(-S2::log(end, start)))};
}

namespace {

void check_options(const ToyExampleOptions& o) {
  if (o.demonstrations < 1 || o.points_per_demonstration < 2 || o.components < 1 ||
      o.reproduction_steps < 2 || !(o.duration > 0.0) || !(o.endpoint_spread >= 0.0))
    throw DataError("make_toy_example: needs >= 1 demonstration, >= 2 points each, >= 1 "
                    "component, >= 2 reproduction steps, duration > 0 and spread >= 0");
  for (const S2::Point* p : {&o.nominal_start, &o.nominal_end, &o.new_start, &o.new_end})
    S2::check_point(*p, "make_toy_example: start/end point");
}

// A point-to-point path from a to b on S2, bulging sideways: in the tangent plane at a,
// v(s) = s d + bump |d| sin(pi s) n, n the unit normal of d = Log_a(b); x(s) = Exp_a(v(s)).
// It starts at a and ends exactly at b (v(1) = d).
S2::Point path_point(const S2::Point& a, const S2::Tangent& d, double bump, double s) {
  const S2::Tangent n(-d.y(), d.x());  // |n| = |d|
  return S2::exp(a, S2::Tangent(s * d + bump * std::sin(std::numbers::pi * s) * n));
}

}  // namespace

ToyExample make_toy_example(const ToyExampleOptions& options) {
  ToyExample out = learn_toy_example(options);
  reproduce_toy_example(out, options);
  return out;
}

ToyExample learn_toy_example(const ToyExampleOptions& options) {
  check_options(options);
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  ToyExample out;
  const int n = options.points_per_demonstration;

  // Demonstrations: ends scattered around the nominal ones, bulge and timing varied a little.
  for (int m = 0; m < options.demonstrations; ++m) {
    const S2::Point start = S2::exp(options.nominal_start,
        S2::Tangent(options.endpoint_spread * normal(rng), options.endpoint_spread * normal(rng)));
    const S2::Point end = S2::exp(options.nominal_end,
        S2::Tangent(options.endpoint_spread * normal(rng), options.endpoint_spread * normal(rng)));
    const double bump = options.bump * (1.0 + 0.25 * normal(rng));
    const double warp = options.timing_variation * std::tanh(normal(rng));  // s = u + w u (1 - u)
    const S2::Tangent d = S2::log(start, end);
    std::vector<Point> demo;
    for (int k = 0; k < n; ++k) {
      const double u = static_cast<double>(k) / (n - 1);
      Point x;
      x << options.duration * u, path_point(start, d, bump, u + warp * u * (1.0 - u));
      demo.push_back(x);
    }
    out.demonstrations.push_back(std::move(demo));
    out.demo_frames.push_back(start_and_end_frames(start, end));
  }

  // Local data (inverse of eq. 26) and one GMM per frame.
  const int frames = 2;
  out.local_data.assign(frames, {});
  for (int j = 0; j < frames; ++j) {
    for (int m = 0; m < options.demonstrations; ++m)
      for (const Point& x : out.demonstrations[m])
        out.local_data[j].push_back(out.demo_frames[m][j].to_local(x));
    TimeBasedOptions<TimeSphere> init;
    init.regularization = options.em.regularization;
    init.mean = options.em.mle;
    const Gmm<TimeSphere> initial =
        init_time_based<0, TimeSphere>(out.local_data[j], options.components, init);
    EmFit<TimeSphere> fit = fit_em<TimeSphere>(out.local_data[j], initial, options.em);
    out.local_models.push_back(std::move(fit.gmm));
    out.em_reports.push_back(std::move(fit.report));
  }
  return out;
}

void reproduce_toy_example(ToyExample& toy, const ToyExampleOptions& options) {
  check_options(options);
  // The new situation and the reproduction.
  toy.new_frames = start_and_end_frames(options.new_start, options.new_end);
  toy.times.clear();
  std::vector<R1::Point> inputs;
  for (int s = 0; s < options.reproduction_steps; ++s) {
    toy.times.push_back(options.duration * s / (options.reproduction_steps - 1));
    inputs.push_back(R1::Point::Constant(toy.times.back()));
  }
  const Model model(toy.local_models, options.reproduction);
  toy.reproduction = model.reproduce(toy.new_frames, inputs);
}

}  // namespace riemlab::toy
