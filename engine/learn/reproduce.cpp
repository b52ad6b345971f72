// Reproducing a fitted skill (reproduce.hpp).
#include "engine/learn/reproduce.hpp"

#include <cmath>
#include <sstream>

#include "engine/errors.hpp"
#include "engine/learn/number_output.hpp"
#include "engine/mixture/tpgmm.hpp"

namespace riemlab::learn {
Reproduction reproduce(const Model& model, std::span<const int> inputs, ConstMatrixRef at,
                       const std::vector<TaskParameters<Manifold>>& frames,
                       const GmrOptions& options) {
  const Manifold& m = model.manifold();
  Reproduction out{FactorSplit(m, inputs), at, {}, {}, {}, {}};
  if (at.rows() != out.split.input().ambient_dim())
    throw DimensionError("reproduce: an input point of " + out.split.input().key() + " has " +
                         std::to_string(out.split.input().ambient_dim()) + " coordinates, got " +
                         std::to_string(at.rows()));
  if (at.cols() == 0) throw DataError("reproduce: no inputs");
  out.means.resize(out.split.output().ambient_dim(), at.cols());
  if (!model.task_parameterized) {
    if (!frames.empty())
      throw DataError("reproduce: the model is a GMM; frames are for a task-parameterized model");
    const Gmr<Manifold> gmr(model.gmm(), inputs, options);
    Gmr<Manifold>::Prediction p;
    Gmr<Manifold>::Workspace work;
    for (Eigen::Index s = 0; s < at.cols(); ++s) {
      gmr.predict(at.col(s), p, work);
      out.means.col(s) = out.split.output().project(p.mean);
      out.covariances.push_back(p.covariance);
      out.reports.push_back(p.report);
    }
    return out;
  }
  if (frames.size() != model.frames.size())
    throw DataError("reproduce: the model has " + std::to_string(model.frames.size()) +
                    " frames; the new situation gives " + std::to_string(frames.size()));
  // The frames' product converges linearly when the frames disagree (far-apart means on S^3):
  // a loose cap, and a report rather than an error when it is reached.
  const TpGmm<Manifold> tp(model.frames, inputs,
                           TpGmmOptions{options, GaussNewtonOptions{1e-10, 1000, false}, true});
  const TpGmm<Manifold>::Reproduction r = tp.reproduce(frames, at);
  for (Eigen::Index s = 0; s < at.cols(); ++s) {
    out.means.col(s) = r.product[s].gaussian.mean();
    out.covariances.push_back(r.product[s].gaussian.covariance());
    out.reports.push_back(r.product[s].report);
  }
  return out;
}

void track(Reproduction& r, const TrackingOptions& options,
           const std::optional<Eigen::VectorXd>& start, int horizon) {
  TrackingReference reference;
  for (Eigen::Index s = 0; s < r.means.cols(); ++s) reference.means.push_back(r.means.col(s));
  reference.covariances = r.covariances;
  const Manifold& o = r.split.output();
  const Eigen::VectorXd from = start ? *start : Eigen::VectorXd(r.means.col(0));
  r.tracked = horizon > 0 ? track_receding(o, from, reference, horizon, options)
                          : riemlab::track(o, from, reference, options);
}

std::vector<FactorError> reproduction_error(const Reproduction& r, ConstMatrixRef truth) {
  const Manifold& o = r.split.output();
  if (truth.rows() != o.ambient_dim() || truth.cols() != r.means.cols())
    throw DimensionError("reproduction_error: " + std::to_string(truth.cols()) +
                         " demonstrated points of " + std::to_string(truth.rows()) +
                         " coordinates for " + std::to_string(r.means.cols()) + " points of " +
                         o.key());
  std::vector<FactorError> out;
  for (int f = 0; f < o.factor_count(); ++f) {
    FactorError e{o.factor(f).name() + " (factor " +
                      std::to_string(r.split.output_factors()[f]) + ")",
                  0.0, 0.0};
    const int at = o.point_offset(f);
    for (Eigen::Index s = 0; s < truth.cols(); ++s) {
      const double d = o.factor(f).distance(r.means.col(s).data() + at, truth.col(s).data() + at);
      e.rms += d * d;
      e.max = std::max(e.max, d);
    }
    e.rms = std::sqrt(e.rms / static_cast<double>(truth.cols()));
    out.push_back(e);
  }
  return out;
}

std::string reproduction_csv(const Reproduction& r) {
  const Manifold& in = r.split.input();
  const Manifold& o = r.split.output();
  std::ostringstream csv;
  for (int i = 0; i < in.ambient_dim(); ++i) csv << (i ? "," : "") << "in_" << i;
  for (int i = 0; i < o.ambient_dim(); ++i) csv << ",mean_" << i;
  for (int i = 0; i < o.dim(); ++i)
    for (int j = 0; j < o.dim(); ++j) csv << ",cov_" << i << "_" << j;
  if (r.tracked) {
    for (int i = 0; i < o.ambient_dim(); ++i) csv << ",track_" << i;
    for (int i = 0; i < o.dim(); ++i) csv << ",vel_" << i;
    for (int i = 0; i < o.dim(); ++i) csv << ",ctl_" << i;
  }
  csv << '\n';
  for (Eigen::Index s = 0; s < r.inputs.cols(); ++s) {
    for (int i = 0; i < in.ambient_dim(); ++i) csv << (i ? "," : "") << shortest(r.inputs(i, s));
    for (int i = 0; i < o.ambient_dim(); ++i) csv << ',' << shortest(r.means(i, s));
    for (int i = 0; i < o.dim(); ++i)
      for (int j = 0; j < o.dim(); ++j) csv << ',' << shortest(r.covariances[s](i, j));
    if (r.tracked) {
      for (int i = 0; i < o.ambient_dim(); ++i) csv << ',' << shortest(r.tracked->states(i, s));
      for (int i = 0; i < o.dim(); ++i) csv << ',' << shortest(r.tracked->velocities(i, s));
      const bool last = s + 1 == r.inputs.cols();
      for (int i = 0; i < o.dim(); ++i)
        csv << ',' << (last ? std::string() : shortest(r.tracked->controls(i, s)));
    }
    csv << '\n';
  }
  return csv.str();
}

json::Value reproduction_json(const Reproduction& r) {
  json::Value out = json::Value::Object{};
  out.set("manifold", r.split.joint().key());
  json::Value inputs = json::Value::Array{};
  for (int f : r.split.input_factors()) inputs.push_back(f);
  out.set("inputs", std::move(inputs));
  out.set("output", r.split.output().key());
  json::Value steps = json::Value::Array{};
  for (Eigen::Index s = 0; s < r.inputs.cols(); ++s) {
    json::Value step = json::Value::Object{};
    step.set("input", array_of(r.inputs.col(s)));
    step.set("mean", array_of(r.means.col(s)));
    json::Value cov = json::Value::Array{};
    for (Eigen::Index i = 0; i < r.covariances[s].rows(); ++i)
      cov.push_back(array_of(r.covariances[s].row(i).transpose()));
    step.set("covariance", std::move(cov));
    step.set("iterations", r.reports[s].iterations);
    step.set("converged", r.reports[s].converged);
    steps.push_back(std::move(step));
  }
  out.set("steps", std::move(steps));
  if (r.tracked) {
    const TrackingResult& t = *r.tracked;
    json::Value track = json::Value::Object{};
    const auto columns = [](const Eigen::MatrixXd& m) {
      json::Value a = json::Value::Array{};
      for (Eigen::Index j = 0; j < m.cols(); ++j) a.push_back(array_of(m.col(j)));
      return a;
    };
    track.set("states", columns(t.states));
    track.set("velocities", columns(t.velocities));
    track.set("controls", columns(t.controls));
    track.set("cost", t.cost);
    track.set("iterations", t.report.iterations);
    track.set("converged", t.report.converged);
    out.set("track", std::move(track));
  }
  return out;
}

}  // namespace riemlab::learn
