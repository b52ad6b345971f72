// The shared parts of a show figure's panels (show_drawn.hpp).
#include "app/show/show_drawn.hpp"

#include <algorithm>

#include "scenes/figures/sphere_drawing.hpp"
#include "engine/gaussian/condition.hpp"

namespace riemlab::show {

namespace colours {
const render::Color data = render::rgba(0.55f, 0.55f, 0.58f);
const render::Color component = figures::palette::purple;
const render::Color reproduction = figures::palette::orange;
const render::Color band = render::rgba(1.0f, 0.87f, 0.72f);
const render::Color conditioned = figures::palette::black;

namespace {
struct Named {
  render::Color colour;
  const char* name;
};
const Named kFrames[] = {{figures::palette::purple, "purple"},
                         {render::rgba(0.0f, 0.55f, 0.55f), "teal"},
                         {render::rgba(0.55f, 0.35f, 0.15f), "brown"},
                         {render::rgba(0.9f, 0.35f, 0.65f), "pink"},
                         {render::rgba(0.45f, 0.5f, 0.1f), "olive"},
                         {render::rgba(0.2f, 0.2f, 0.5f), "navy"}};
}  // namespace

render::Color frame(std::size_t j) { return kFrames[j % std::size(kFrames)].colour; }
std::string frame_name(std::size_t j) { return kFrames[j % std::size(kFrames)].name; }
}  // namespace colours

Track::Track(const learn::Reproduction& r, int axis) : source(r) {
  const FactorSplit& split = r.split;
  joint.resize(split.joint().ambient_dim(), r.means.cols());
  joint(split.input_point(), Eigen::indexing::all) = r.inputs;
  joint(split.output_point(), Eigen::indexing::all) = r.means;
  const bool axis_is_input = split.input_factors().size() == 1 && split.input_factors().front() == axis;
  for (Eigen::Index s = 0; s < joint.cols(); ++s)
    axis_values.push_back(axis_is_input ? joint(split.joint().point_offset(axis), s) : static_cast<double>(s));
}

bool Track::is_output(int factor) const {
  const std::vector<int>& out = source.split.output_factors();
  return std::find(out.begin(), out.end(), factor) != out.end();
}

Eigen::VectorXd Track::point(int factor, int step) const {
  const Manifold& m = source.split.joint();
  return joint.col(step).segment(m.point_offset(factor), m.factor(factor).ambient_dim());
}

Eigen::MatrixXd Track::covariance(int factor, int step) const {
  const std::vector<int>& out = source.split.output_factors();
  const Manifold& o = source.split.output();
  const auto at = std::find(out.begin(), out.end(), factor) - out.begin();
  const int offset = o.tangent_offset(static_cast<int>(at)), d = o.factor(static_cast<int>(at)).dim();
  return source.covariances[static_cast<std::size_t>(step)].block(offset, offset, d, d);
}

std::string Drawn::coordinates(int factor) const {
  std::string out;
  for (int i = m.point_offset(factor); i < m.point_offset(factor + 1); ++i)
    out += (i > m.point_offset(factor) ? ", " : "") + columns[static_cast<std::size_t>(i)];
  return out;
}

std::string Drawn::heading(int factor) const {
  return "factor " + std::to_string(factor) + ": " + factor_symbol(m, factor) + " (" + coordinates(factor) + ")";
}

std::string Drawn::models_phrase() const {
  if (models.size() == 1 && models.front().name.empty())
    return "the K = " + std::to_string(models.front().gmm.size()) + " components";
  std::string ks;
  for (std::size_t j = 0; j < models.size(); ++j)
    ks += (j ? ", " : "") + std::to_string(models[j].gmm.size());
  return "each frame's GMM (K = " + ks + ")";
}

Gaussian<Manifold> factor_marginal(const Gaussian<Manifold>& g, int factor) {
  const int factors[] = {factor};
  return marginal(g, factors);
}

std::vector<int> marked_steps(int steps, int most) {
  std::vector<int> out;
  if (steps <= 0) return out;
  const int n = std::clamp(most, 1, steps);
  for (int i = 0; i < n; ++i) {
    const int s = n == 1 ? 0 : static_cast<int>((static_cast<long long>(steps - 1) * i) / (n - 1));
    if (out.empty() || out.back() != s) out.push_back(s);
  }
  return out;
}

}  // namespace riemlab::show
