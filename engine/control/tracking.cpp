// Tracking a reference distribution by a batch LQR in tangent space (tracking.hpp,
// docs/control.md).
#include "engine/control/tracking.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "engine/errors.hpp"
#include "engine/gaussian/gaussian.hpp"

namespace riemlab {
namespace {

// At most this many halvings of a Gauss-Newton step that increases the cost.
constexpr int kMaxHalvings = 20;

// The reference checked once: each step's Gaussian (its precision), the velocity targets.
struct Targets {
  std::vector<Gaussian<Manifold>> gaussians;
  const TrackingReference& reference;
};

Targets checked(const Manifold& m, const TrackingReference& r, const TrackingOptions& o) {
  if (!(o.dt > 0.0) || !std::isfinite(o.dt) || !(o.control_cost > 0.0) ||
      !std::isfinite(o.control_cost))
    throw Error("track: needs dt > 0 and control_cost > 0 (got " + format(o.dt) + ", " +
                format(o.control_cost) + ")");
  detail::check_options(o.gauss_newton, "track");
  const std::size_t steps = r.means.size();
  if (steps < 2) throw DataError("track: a reference of " + std::to_string(steps) +
                                 " steps (at least 2)");
  if (r.covariances.size() != steps)
    throw DimensionError("track: " + std::to_string(r.covariances.size()) + " covariances for " +
                         std::to_string(steps) + " means");
  if (static_cast<long long>(steps) * m.dim() > kMaxTrackingUnknowns)
    throw DataError("track: " + std::to_string(steps) + " steps of dimension " +
                    std::to_string(m.dim()) + " are " + std::to_string(steps * m.dim()) +
                    " unknowns, more than the " + std::to_string(kMaxTrackingUnknowns) +
                    " of one batch; use a receding horizon (track_receding)");
  if (!r.velocities.empty() && r.velocities.size() != steps)
    throw DimensionError("track: " + std::to_string(r.velocities.size()) +
                         " velocity targets for " + std::to_string(steps) + " means");
  if (!(r.velocity_precision >= 0.0) || !std::isfinite(r.velocity_precision))
    throw Error("track: velocity_precision must be finite and >= 0 (got " +
                format(r.velocity_precision) + ")");
  Targets t{{}, r};
  for (std::size_t s = 0; s < steps; ++s) {
    try {
      t.gaussians.emplace_back(m, r.means[s], r.covariances[s]);
      if (!r.velocities.empty()) m.check_tangent_size(r.velocities[s].size(), "velocity target");
    } catch (const Error&) {
      rethrow_with_prefix("track: reference step " + std::to_string(s) + ": ");
    }
  }
  return t;
}

// The trajectory of the controls u from (x0, v0): points, velocities, and the transports R_t
// between consecutive points.
struct Rollout {
  Eigen::MatrixXd x, v;
  std::vector<Eigen::MatrixXd> transport;  // R_t: x_t -> x_{t+1}
};

Rollout roll_out(const Manifold& m, ConstVectorRef x0, ConstVectorRef v0, const Eigen::MatrixXd& u,
                 double dt) {
  const Eigen::Index steps = u.cols() + 1;
  Rollout r{Eigen::MatrixXd(m.ambient_dim(), steps), Eigen::MatrixXd(m.dim(), steps), {}};
  r.x.col(0) = x0;
  r.v.col(0) = v0;
  for (Eigen::Index t = 0; t + 1 < steps; ++t) {
    const Eigen::VectorXd step = dt * r.v.col(t) + 0.5 * dt * dt * u.col(t);
    r.x.col(t + 1) = m.exp(r.x.col(t), step);
    r.transport.push_back(m.transport(r.x.col(t), r.x.col(t + 1)));
    r.v.col(t + 1) = r.transport.back() * (r.v.col(t) + dt * u.col(t));
  }
  return r;
}

// The residuals y and weights W of the cost at the rollout, stacked as [position; velocity] per
// step, and the cost there.
struct Linearised {
  Eigen::VectorXd y, w_diag_velocity;
  std::vector<Eigen::MatrixXd> q;  // Q_t, position blocks
  double cost = 0.0;
};

Linearised linearise(const Manifold& m, const Targets& targets, const Rollout& r,
                     const Eigen::MatrixXd& u, const TrackingOptions& o) {
  const int d = m.dim();
  const Eigen::Index steps = r.x.cols();
  Linearised l{Eigen::VectorXd::Zero(2 * d * steps), {}, {}, 0.0};
  const double qv = targets.reference.velocity_precision;
  for (Eigen::Index t = 0; t < steps; ++t) {
    const Gaussian<Manifold>& g = targets.gaussians[t];
    const Eigen::VectorXd e = m.log(r.x.col(t), g.mean());
    Eigen::MatrixXd q = g.precision();
    Eigen::MatrixXd to_here;
    if (o.transport_precisions || !targets.reference.velocities.empty()) {
      to_here = m.transport(g.mean(), r.x.col(t));
      if (o.transport_precisions) q = to_here * q * to_here.transpose();
    }
    l.y.segment(2 * d * t, d) = e;
    l.cost += e.dot(q * e);
    if (!targets.reference.velocities.empty() && qv > 0.0) {
      const Eigen::VectorXd w = to_here * targets.reference.velocities[t] - r.v.col(t);
      l.y.segment(2 * d * t + d, d) = w;
      l.cost += qv * w.squaredNorm();
    }
    l.q.push_back(std::move(q));
  }
  l.cost += o.control_cost * u.squaredNorm();
  return l;
}

// Su: the stacked deviations [delta_t; delta v_t] of every step as a linear map of the stacked
// control deviations, along the rollout (deviations move with the transports R_t).
Eigen::MatrixXd sensitivity(const Rollout& r, int d, double dt) {
  const Eigen::Index steps = r.x.cols(), controls = steps - 1;
  Eigen::MatrixXd su = Eigen::MatrixXd::Zero(2 * d * steps, d * controls);
  for (Eigen::Index t = 0; t + 1 < steps; ++t) {
    const Eigen::MatrixXd& rt = r.transport[t];
    const auto from = su.middleRows(2 * d * t, 2 * d);
    auto to = su.middleRows(2 * d * (t + 1), 2 * d);
    // [delta; delta v] <- blockdiag(R, R) ([[I, dt I], [0, I]] [delta; delta v] + [[dt^2/2], [dt]] du_t)
    to.topRows(d) = rt * (from.topRows(d) + dt * from.bottomRows(d));
    to.bottomRows(d) = rt * from.bottomRows(d);
    to.block(0, d * t, d, d) += 0.5 * dt * dt * rt;
    to.block(d, d * t, d, d) += dt * rt;
  }
  return su;
}

}  // namespace

TrackingResult track(const Manifold& m, ConstVectorRef start, const TrackingReference& reference,
                     const TrackingOptions& options,
                     const std::optional<Eigen::VectorXd>& start_velocity) {
  constexpr std::string_view op = "track";
  const Targets targets = checked(m, reference, options);
  m.check_point_size(start.size(), "track: start");
  m.check_point(start, "track: start");
  const Eigen::VectorXd x0 = m.project(start);
  const Eigen::VectorXd v0 = start_velocity ? *start_velocity : Eigen::VectorXd::Zero(m.dim());
  m.check_tangent_size(v0.size(), "track: start velocity");
  check_tangent(v0, "track: start velocity");

  const int d = m.dim();
  const Eigen::Index steps = static_cast<Eigen::Index>(reference.means.size());
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(d, steps - 1);
  TrackingResult out;
  Rollout r = roll_out(m, x0, v0, u, options.dt);
  for (;;) {
    const Linearised l = linearise(m, targets, r, u, options);
    const Eigen::MatrixXd su = sensitivity(r, d, options.dt);
    // W Su, row block by row block: Q_t on positions, q_v I on velocities.
    Eigen::MatrixXd wsu = su;
    for (Eigen::Index t = 0; t < steps; ++t) {
      wsu.middleRows(2 * d * t, d) = l.q[t] * su.middleRows(2 * d * t, d);
      wsu.middleRows(2 * d * t + d, d) *= reference.velocities.empty() ? 0.0 : reference.velocity_precision;
    }
    Eigen::VectorXd wy = l.y;
    for (Eigen::Index t = 0; t < steps; ++t) {
      wy.segment(2 * d * t, d) = l.q[t] * l.y.segment(2 * d * t, d);
      wy.segment(2 * d * t + d, d) *= reference.velocities.empty() ? 0.0 : reference.velocity_precision;
    }
    Eigen::MatrixXd normal = su.transpose() * wsu;
    normal.diagonal().array() += options.control_cost;
    const Eigen::Map<const Eigen::VectorXd> u_flat(u.data(), u.size());
    const Eigen::VectorXd rhs = su.transpose() * wy - options.control_cost * u_flat;
    const Eigen::LLT<Eigen::MatrixXd> llt(normal);
    const Eigen::VectorXd du = llt.solve(rhs);
    // The Gauss-Newton step; halved while it would raise the cost by more than a tenth (far
    // from the trajectory the linearisation can overshoot on a curved manifold). Near the end
    // the full steps are taken: the iteration's fixed point is where the linearised problem asks
    // for no change.
    double alpha = 1.0;
    Eigen::MatrixXd tried;
    for (int halvings = 0;; ++halvings) {
      tried = u + alpha * Eigen::Map<const Eigen::MatrixXd>(du.data(), d, steps - 1);
      Rollout next = roll_out(m, x0, v0, tried, options.dt);
      const double cost = linearise(m, targets, next, tried, options).cost;
      if ((std::isfinite(cost) && cost <= 1.1 * l.cost) || halvings == kMaxHalvings) {
        r = std::move(next);
        break;
      }
      alpha *= 0.5;
    }
    u = std::move(tried);
    if (detail::record_step(out.report, alpha * du.norm(), options.gauss_newton, op)) break;
  }
  detail::finish(out.report, options.gauss_newton, op);
  out.cost = linearise(m, targets, r, u, options).cost;
  out.states = std::move(r.x);
  out.velocities = std::move(r.v);
  out.controls = std::move(u);
  return out;
}

TrackingResult track_receding(const Manifold& m, ConstVectorRef start,
                              const TrackingReference& reference, int horizon,
                              const TrackingOptions& options) {
  const Targets targets = checked(m, reference, options);  // the whole reference, once
  if (horizon < 2 || static_cast<long long>(horizon) * m.dim() > kMaxTrackingUnknowns)
    throw DataError("track_receding: a horizon of " + std::to_string(horizon) +
                    " steps (2 to " + std::to_string(kMaxTrackingUnknowns / m.dim()) + ")");
  m.check_point_size(start.size(), "track: start");
  m.check_point(start, "track: start");
  const Eigen::Index steps = static_cast<Eigen::Index>(reference.means.size());
  TrackingResult out;
  out.states.resize(m.ambient_dim(), steps);
  out.velocities.resize(m.dim(), steps);
  out.controls.resize(m.dim(), steps - 1);
  out.states.col(0) = m.project(start);
  out.velocities.col(0).setZero();
  for (Eigen::Index k = 0; k + 1 < steps; ++k) {
    const Eigen::Index end = std::min(steps, k + horizon);
    TrackingReference window;
    window.means.assign(reference.means.begin() + k, reference.means.begin() + end);
    window.covariances.assign(reference.covariances.begin() + k, reference.covariances.begin() + end);
    if (!reference.velocities.empty())
      window.velocities.assign(reference.velocities.begin() + k, reference.velocities.begin() + end);
    window.velocity_precision = reference.velocity_precision;
    const TrackingResult solve = [&] {
      try {
        return track(m, out.states.col(k), window, options, Eigen::VectorXd(out.velocities.col(k)));
      } catch (const Error&) {
        rethrow_with_prefix("track_receding: step " + std::to_string(k) + ": ");
      }
    }();
    out.controls.col(k) = solve.controls.col(0);
    out.states.col(k + 1) = solve.states.col(1);
    out.velocities.col(k + 1) = solve.velocities.col(1);
    out.report.iterations += solve.report.iterations;
    out.report.steps.push_back(solve.report.final_step);
    out.report.final_step = solve.report.final_step;
  }
  out.report.converged = true;
  // The cost of the trajectory flown, with the whole reference.
  Rollout r{out.states, out.velocities, {}};
  out.cost = linearise(m, targets, r, out.controls, options).cost;
  return out;
}

}  // namespace riemlab
