// Reading what a show figure is drawn from (show_input.hpp).
#include "app/show/show_input.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/errors.hpp"
#include "engine/io/input_file.hpp"
#include "engine/learn/frames_file.hpp"

namespace riemlab::show {
namespace {

// The manifold a demonstrations CSV names on its first line ("# manifold: NAME"), if it does.
std::optional<std::string> named_manifold(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  const std::size_t at = line.find("manifold:");
  if (line.rfind('#', 0) != 0 || at == std::string::npos) return std::nullopt;
  std::string name = line.substr(at + 9);
  name.erase(0, name.find_first_not_of(" \t"));
  name.erase(name.find_last_not_of(" \t\r") + 1);
  return name;
}

learn::DemonstrationSet read_data(const std::string& path, const Manifold& m) {
  const std::string text = io::read_input_file(path, io::kMaxCsvBytes, "a demonstrations CSV");
  if (const auto name = named_manifold(text)) {
    Manifold named = m;
    try {
      named = Manifold::parse(*name);
    } catch (const DimensionError&) {
      // The reader names the line and what is wrong with the name.
    }
    if (!(named == m))
      throw DataError(path + " holds demonstrations on " + named.key() +
                      " (its '# manifold:' line), but the model is on " + m.key() +
                      ": they must be on the same manifold");
  }
  return learn::parse_demonstrations_csv(text, path, m);
}

// A frames file lists either one situation ("frames") or every demonstration's frames.
bool lists_demonstrations(const std::string& path) {
  const json::Value v = json::parse_file(path);
  return v.is_object() && v.contains("demonstrations");
}

void read_frames(ShowInput& in, const std::string& path) {
  if (!in.model.task_parameterized)
    throw DataError(path + ": frames are for a task-parameterized model; " + in.model_source +
                    " is a GMM");
  if (lists_demonstrations(path)) {
    if (!in.data)
      throw DataError(path + " lists the demonstrations' frames: give the demonstrations too "
                      "(--data DEMOS.csv), or a new situation's frames");
    in.demonstration_frames = learn::read_demonstration_frames(path, *in.data);
    if (in.demonstration_frames.front().size() != in.model.frames.size())
      throw DataError(path + ": " + std::to_string(in.demonstration_frames.front().size()) +
                      " frames per demonstration, but the model has " +
                      std::to_string(in.model.frames.size()));
    return;
  }
  in.frames = learn::read_frames(path, in.model.manifold());
  if (in.frames.size() != in.model.frames.size())
    throw DataError(path + ": " + std::to_string(in.frames.size()) + " frames, but the model " +
                    in.model_source + " has " + std::to_string(in.model.frames.size()));
}

}  // namespace

ShowInput read_show_input(const ShowFiles& files) {
  ShowInput in;
  in.model = learn::read_model(files.model);
  in.model_source = files.model;
  const Manifold& m = in.model.manifold();
  if (files.manifold && !(Manifold::parse(*files.manifold) == m))
    throw DataError("--manifold " + Manifold::parse(*files.manifold).key() + " differs from the "
                    "manifold of the model " + files.model + ", " + m.key());
  if (files.data) in.data = read_data(*files.data, m);
  if (files.frames) read_frames(in, *files.frames);
  if (files.reproduction) {
    in.reproduction = read_reproduction(*files.reproduction, m, files.inputs);
    in.reproduction_source = "the file " + std::filesystem::path(*files.reproduction).filename().string();
  }
  return in;
}

std::pair<double, double> input_range(const ShowInput& input, int factor) {
  const Manifold& m = input.model.manifold();
  const int at = m.point_offset(factor);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  if (input.data) {
    for (const learn::Demonstration& d : input.data->demos) {
      low = std::min(low, d.points.row(at).minCoeff());
      high = std::max(high, d.points.row(at).maxCoeff());
    }
  } else {
    for (const Gmm<Manifold>& gmm : input.model.frames)
      for (const Gaussian<Manifold>& g : gmm.components()) {
        const double sd = std::sqrt(g.covariance()(m.tangent_offset(factor), m.tangent_offset(factor)));
        low = std::min(low, g.mean()[at] - 2.0 * sd);
        high = std::max(high, g.mean()[at] + 2.0 * sd);
      }
  }
  if (!(high > low)) high = low + 1.0;
  return {low, high};
}

std::optional<learn::Reproduction> default_reproduction(const ShowInput& input, int steps,
                                                        std::string& source) {
  const Manifold& m = input.model.manifold();
  if (m.factor_count() < 2 || m.factor(0).name() != "R1") return std::nullopt;
  if (input.model.task_parameterized && input.frames.empty()) return std::nullopt;
  const auto [low, high] = input_range(input, 0);
  Eigen::MatrixXd at(1, steps);
  for (int i = 0; i < steps; ++i) at(0, i) = low + (high - low) * i / std::max(steps - 1, 1);
  const int inputs[] = {0};
  source = std::string(input.model.task_parameterized ? "TP-GMM" : "GMR") + " on factor 0 over " +
           (input.data ? "the data's range" : "the components' means ± 2 σ");
  return learn::reproduce(input.model, inputs, at, input.frames);
}

}  // namespace riemlab::show
