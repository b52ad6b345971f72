// From a ShowInput to what the panels draw (show_drawn.hpp): the models and data as the figure
// shows them, a GMM's as they are, a TP-GMM's moved to the new situation (eqs. (26)-(27),
// Sec. III-D) or, without one, each frame's in its own coordinates (the demonstrations seen from
// that frame when their frames are given).
#include <algorithm>
#include <cmath>

#include "app/show/show_figure.hpp"
#include "app/show/show_drawn.hpp"
#include "app/show/show_notes.hpp"
#include "app/show/show_prepare.hpp"
#include "engine/errors.hpp"

namespace riemlab::show {
namespace {

// Every `stride`-th sample of `points` (the last always), with its axis values.
DrawnDemo thinned(const Eigen::MatrixXd& points, const Manifold& m, int axis, long long stride,
                  const render::Color& colour) {
  DrawnDemo d;
  d.colour = colour;
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < points.cols(); i += stride) keep.push_back(i);
  if (keep.back() != points.cols() - 1) keep.push_back(points.cols() - 1);
  d.points.resize(points.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t k = 0; k < keep.size(); ++k) {
    d.points.col(static_cast<Eigen::Index>(k)) = points.col(keep[k]);
    d.axis_values.push_back(axis >= 0 ? points(m.point_offset(axis), keep[k]) : static_cast<double>(keep[k]));
  }
  return d;
}

void add_demonstrations(Drawn& d, const ShowInput& in, int axis) {
  if (!in.data) return;
  const learn::DemonstrationSet& data = *in.data;
  d.demonstrations = data.demos.size();
  d.data_samples = data.samples();
  const std::size_t shown = std::min(data.demos.size(), kMaxDrawnDemonstrations);
  long long samples = 0;
  for (std::size_t i = 0; i < shown; ++i) samples += data.demos[i].points.cols();
  const bool local = d.local_view;
  if (local && in.demonstration_frames.empty()) {
    d.data_hidden = true;
    return;
  }
  const std::size_t sets = local ? in.model.frames.size() : 1;
  const long long stride = std::max(1LL, (samples * static_cast<long long>(sets) + kMaxDrawnSamples - 1) / kMaxDrawnSamples);
  for (std::size_t j = 0; j < sets; ++j) {
    render::Color colour = local ? colours::frame(j) : colours::data;
    if (local) colour.w() = 0.45f;
    for (std::size_t i = 0; i < shown; ++i) {
      Eigen::MatrixXd points = data.demos[i].points;
      if (local)
        for (Eigen::Index s = 0; s < points.cols(); ++s)
          points.col(s) = in.demonstration_frames[i][j].to_local(data.demos[i].points.col(s));
      d.demos.push_back(thinned(points, d.m, axis, stride, colour));
    }
  }
}

void add_models(Drawn& d, const ShowInput& in) {
  const learn::Model& model = in.model;
  if (!model.task_parameterized) {
    d.models.push_back({model.gmm(), colours::component, ""});
    return;
  }
  for (std::size_t j = 0; j < model.frames.size(); ++j) {
    const std::string name = "frame " + std::to_string(j + 1);
    if (d.local_view) {
      d.models.push_back({model.frames[j], colours::frame(j), name});
    } else {
      d.models.push_back({in.frames[j].to_global(model.frames[j]), colours::frame(j), name});
      d.frames.push_back({in.frames[j].b(), in.frames[j].a(), colours::frame(j), name});
    }
  }
}

}  // namespace

Drawn prepare_drawn(const ShowInput& in, const ShowOptions& options) {
  const Manifold& m = in.model.manifold();
  const int axis = axis_factor(in);
  Drawn d{m, plan_layout(m, axis), {}, "", {}, {}, 0, 0, {}, in.reproduction_source, {}, {}, false, false, options.marks};
  d.columns = in.data ? in.data->columns : learn::default_columns(m);
  for (std::string& c : d.columns) c = literal_text(c);
  d.reproduction_source = literal_text(in.reproduction_source);
  d.axis_name = axis >= 0 ? d.columns[static_cast<std::size_t>(m.point_offset(axis))] : "sample";
  d.local_view = in.model.task_parameterized && in.frames.empty();
  add_models(d, in);
  add_demonstrations(d, in, axis);
  if (in.reproduction) d.reproduction.emplace(*in.reproduction, axis);
  if (options.condition_at && axis >= 0 && (!in.model.task_parameterized || !in.frames.empty())) {
    Eigen::MatrixXd at(1, 1);
    at(0, 0) = *options.condition_at;
    const int inputs[] = {axis};
    d.conditioned.emplace(learn::reproduce(in.model, inputs, at, in.frames), axis);
  }
  return d;
}

}  // namespace riemlab::show
