#include "engine/bimanual/bimanual_json.hpp"

namespace riemlab::bimanual {

namespace {

template <class Derived>
json::Value vector_json(const Eigen::MatrixBase<Derived>& v) {
  json::Value::Array a;
  for (Eigen::Index i = 0; i < v.size(); ++i) a.emplace_back(v(i));
  return json::Value(std::move(a));
}

template <class Derived>
json::Value matrix_json(const Eigen::MatrixBase<Derived>& m) {
  json::Value::Array rows;
  for (Eigen::Index i = 0; i < m.rows(); ++i) rows.push_back(vector_json(m.row(i)));
  return json::Value(std::move(rows));
}

template <class T>
json::Value numbers_json(const std::vector<T>& v) {
  json::Value::Array a;
  for (const T& x : v) a.emplace_back(x);
  return json::Value(std::move(a));
}

json::Value hand_json(const HandSummary& h) {
  json::Value v;
  v.set("mean_position_m", vector_json(h.mean_position));
  v.set("position_covariance_m2", matrix_json(h.position_covariance));
  v.set("mean_orientation_wxyz", vector_json(h.mean_orientation));
  v.set("axes_columns", matrix_json(h.axes));
  v.set("orientation_covariance_tangent", matrix_json(h.orientation_covariance));
  json::Value tips;
  for (const auto& c : h.axis_tip_covariances) tips.push_back(matrix_json(c));
  v.set("axis_tip_covariances_unit_axis", std::move(tips));
  return v;
}

}  // namespace

json::Value to_json(const BoxStatistics& box) {
  json::Value v;
  v.set("count", box.count);
  v.set("minimum", box.minimum);
  v.set("lower_quartile", box.lower_quartile);
  v.set("median", box.median);
  v.set("upper_quartile", box.upper_quartile);
  v.set("maximum", box.maximum);
  v.set("lower_whisker", box.lower_whisker);
  v.set("upper_whisker", box.upper_whisker);
  v.set("whisker_reach_iqr", kWhiskerReach);
  v.set("far_outlier_reach_iqr", kFarOutlierReach);
  json::Value outliers = json::Value::Array{};
  for (const auto& o : box.outliers) {
    json::Value item;
    item.set("index", o.index);
    item.set("value", o.value);
    item.set("far", o.far);
    outliers.push_back(std::move(item));
  }
  v.set("outliers", std::move(outliers));
  return v;
}

json::Value to_json(const CrossvalResult& result) {
  json::Value v;
  json::Value design;
  design.set("demonstrations_per_location", result.design.demonstrations_per_location);
  design.set("training_size", result.design.training_size);
  design.set("demonstrations", result.demonstration_ids.size());
  design.set("splits", result.splits.size());
  v.set("design", std::move(design));
  v.set("error_statistic", "mean over validation samples of ||Log_{q_hat}(q_R)|| (rad, S3 tangent)");
  v.set("threads", result.threads);
  json::Value demos = json::Value::Array{};
  for (std::size_t i = 0; i < result.demonstration_ids.size(); ++i) {
    json::Value d;
    d.set("index", i);
    d.set("id", result.demonstration_ids[i]);
    d.set("location", result.demonstration_locations[i]);
    demos.push_back(std::move(d));
  }
  v.set("demonstrations", std::move(demos));
  json::Value splits = json::Value::Array{};
  for (std::size_t i = 0; i < result.splits.size(); ++i) {
    const SplitResult& s = result.splits[i];
    json::Value item;
    item.set("index", i);
    item.set("training_ids", numbers_json(s.training_ids));
    item.set("validation_ids", numbers_json(s.validation_ids));
    item.set("error", s.error);
    item.set("disjoint_locations", s.disjoint_locations);
    item.set("validation_samples", s.validation_samples);
    item.set("mle_iterations", s.mle_iterations);
    item.set("max_condition_iterations", s.max_condition_iterations);
    splits.push_back(std::move(item));
  }
  v.set("splits", std::move(splits));
  v.set("errors", numbers_json(result.errors()));
  v.set("box", to_json(result.box));
  return v;
}

json::Value to_json(const PoseModelSummary& summary) {
  json::Value v;
  json::Value blocks = json::Value::Array{};
  for (const MatrixBlock& b : summary.blocks) {
    json::Value item;
    item.set("name", b.name);
    item.set("offset", b.offset);
    item.set("size", b.size);
    blocks.push_back(std::move(item));
  }
  v.set("blocks", std::move(blocks));
  json::Value rects = json::Value::Array{};
  for (const MatrixRectangle& r : summary.reproduction_blocks) {
    json::Value item;
    item.set("label", r.label);
    item.set("row", r.row);
    item.set("rows", r.rows);
    item.set("col", r.col);
    item.set("cols", r.cols);
    rects.push_back(std::move(item));
  }
  v.set("reproduction_blocks", std::move(rects));
  v.set("covariance", matrix_json(summary.covariance));
  v.set("correlation", matrix_json(summary.correlation));
  v.set("left", hand_json(summary.left));
  v.set("right", hand_json(summary.right));
  return v;
}

json::Value to_json(const Reproduction& r) {
  json::Value v;
  v.set("demonstration_id", r.demonstration_id);
  v.set("pose_layout", "xL(3), qL(4, w first), xR(3), qR(4)");
  v.set("time_s", numbers_json(r.time));
  json::Value demonstrated = json::Value::Array{}, reproduced = json::Value::Array{},
              covariances = json::Value::Array{};
  for (const Pose& p : r.demonstrated) demonstrated.push_back(vector_json(p));
  for (const Pose& p : r.reproduced) reproduced.push_back(vector_json(p));
  for (const auto& c : r.right_orientation_covariance) covariances.push_back(matrix_json(c));
  v.set("demonstrated", std::move(demonstrated));
  v.set("reproduced", std::move(reproduced));
  v.set("right_orientation_covariance", std::move(covariances));
  v.set("rotation_error", numbers_json(r.rotation_error));
  return v;
}

}  // namespace riemlab::bimanual
