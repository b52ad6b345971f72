#include "app/gui/figure_parameters.hpp"

#include <cmath>
#include <utility>

namespace riemlab::gui {
namespace {

class Collector final : public figures::ParameterVisitor {
 public:
  explicit Collector(FigureFields& out) : out_(out) {}

  void point(const std::string& path, Eigen::Vector3d& x) override { out_.points.push_back({path, &x}); }
  void gaussian(const std::string& path, Eigen::Vector3d& mean, Eigen::Matrix2d& covariance) override {
    out_.gaussians.push_back({path, &mean, &covariance});
  }
  void toggle(const std::string& path, bool& on) override { out_.toggles.push_back({path, &on}); }
  void scalar(const std::string& path, double value) override { out_.scalars.push_back({path, value}); }
  void product(const std::vector<Eigen::Vector3d>& means, const std::vector<Eigen::Matrix2d>& covariances,
               const Eigen::Vector3d& initial) override {
    out_.product = FigureFields::ProductOf{means, covariances, initial};
  }
  void conditioning(double t, const Eigen::Vector3d& x, const Eigen::Matrix3d& covariance, double t_min,
                    double t_max, int steps) override {
    out_.conditioning = FigureFields::Conditioning{t, x, covariance, t_min, t_max, steps};
  }

 private:
  FigureFields& out_;
};

// x rounded to 1 / scale.
double rounded(double x, double scale) { return std::round(x * scale) / scale; }

}  // namespace

json::Value& member_at(json::Value& config, const std::string& path) {
  const JsonPath full = parse_json_path(path);
  const auto* key = std::get_if<std::string>(&full.steps.back());
  if (key == nullptr || full.steps.size() < 2) return value_at(config, full);
  JsonPath parent = full;
  parent.steps.pop_back();
  json::Value& object = value_at(config, parent);
  if (!object.is_object()) return value_at(config, full);  // (throws, naming the step)
  if (!object.contains(*key)) object.set(*key, json::Value());
  return value_at(config, full);
}

FigureFields fields_of(figures::FigureParameters& parameters) {
  FigureFields out;
  Collector collector(out);
  parameters.visit(collector);
  return out;
}

void write_point(json::Value& config, const std::string& path, const Eigen::Vector3d& x) {
  const Eigen::Vector3d u = x.normalized();
  member_at(config, path) = json::Value::Array{rounded(u.x(), 1e6), rounded(u.y(), 1e6), rounded(u.z(), 1e6)};
}

void write_matrix(json::Value& config, const std::string& path, const Eigen::Matrix2d& m) {
  const auto r = [](double x) { return rounded(x, 1e12); };
  member_at(config, path) = json::Value::Array{json::Value::Array{r(m(0, 0)), r(m(0, 1))},
                                          json::Value::Array{r(m(1, 0)), r(m(1, 1))}};
}

void write_bool(json::Value& config, const std::string& path, bool on) { member_at(config, path) = on; }

}  // namespace riemlab::gui
