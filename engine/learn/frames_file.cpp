// Frames files (frames_file.hpp).
#include "engine/learn/frames_file.hpp"

#include <unordered_map>

#include "engine/errors.hpp"
#include "engine/learn/model_file.hpp"

namespace riemlab::learn {
namespace {

constexpr std::size_t kMaxFramesPerSituation = 64;

json::Value header(const Manifold& m) {
  json::Value out = json::Value::Object{};
  out.set("format", "riemlab-frames");
  out.set("version", kModelVersion);
  out.set("manifold", m.key());
  return out;
}

void check_header(const json::Value& v, const Manifold& m) {
  const json::Value& format = v["format"];
  if (format.string() != "riemlab-frames")
    throw format.error("'" + format.string() + "' is not a frames file ('riemlab-frames')");
  const json::Value& version = v["version"];
  if (version.integer() != kModelVersion)
    throw version.error(std::to_string(version.integer()) + " is a version this riemlab does "
                        "not read (it reads version " + std::to_string(kModelVersion) + ")");
  const json::Value& name = v["manifold"];
  const Manifold given = [&] {
    try {
      return Manifold::parse(name.string());
    } catch (const DimensionError& e) {
      throw name.error(e.what());
    }
  }();
  if (!(given == m))
    throw name.error("the frames are on " + given.key() + ", the model and data on " + m.key());
}

TaskParameters<Manifold> frame_from_json(const json::Value& f, const Manifold& m) {
  const json::Value& a = f["A"];
  const json::Value& b = f["b"];
  if (!a.is_array() || static_cast<int>(a.size()) != m.dim())
    throw a.error("expected a " + std::to_string(m.dim()) + " x " + std::to_string(m.dim()) +
                  " matrix (rows of numbers)");
  Eigen::MatrixXd am(m.dim(), m.dim());
  for (int i = 0; i < m.dim(); ++i) {
    const std::vector<double> row = a.at(i).numbers(m.dim());
    for (int j = 0; j < m.dim(); ++j) am(i, j) = row[j];
  }
  const std::vector<double> bv = b.numbers(m.ambient_dim());
  try {
    return TaskParameters<Manifold>(m, am, Eigen::Map<const Eigen::VectorXd>(bv.data(), bv.size()));
  } catch (const Error& e) {
    throw f.error(e.what());
  }
}

std::vector<TaskParameters<Manifold>> frame_list(const json::Value& frames, const Manifold& m) {
  if (!frames.is_array() || frames.size() == 0 || frames.size() > kMaxFramesPerSituation)
    throw frames.error("expected 1 to " + std::to_string(kMaxFramesPerSituation) + " frames");
  std::vector<TaskParameters<Manifold>> out;
  for (const json::Value& f : frames.as_array()) out.push_back(frame_from_json(f, m));
  return out;
}

json::Value frame_json(const TaskParameters<Manifold>& f) {
  json::Value a = json::Value::Array{};
  for (Eigen::Index i = 0; i < f.a().rows(); ++i) {
    json::Value row = json::Value::Array{};
    for (Eigen::Index j = 0; j < f.a().cols(); ++j) row.push_back(f.a()(i, j));
    a.push_back(std::move(row));
  }
  json::Value b = json::Value::Array{};
  for (double x : f.b()) b.push_back(x);
  json::Value out = json::Value::Object{};
  out.set("A", std::move(a));
  out.set("b", std::move(b));
  return out;
}

json::Value frames_array(const std::vector<TaskParameters<Manifold>>& frames) {
  json::Value out = json::Value::Array{};
  for (const auto& f : frames) out.push_back(frame_json(f));
  return out;
}

json::Value located_parse(const std::string& path) { return json::parse_file(path); }

}  // namespace

std::vector<TaskParameters<Manifold>> frames_from_json(const json::Value& v, const Manifold& m) {
  check_header(v, m);
  return frame_list(v["frames"], m);
}

std::vector<TaskParameters<Manifold>> read_frames(const std::string& path, const Manifold& m) {
  const json::Value v = located_parse(path);
  try {
    return frames_from_json(v, m);
  } catch (const json::TypeError& e) {
    throw json::TypeError(json::located(path, e), e.line);
  }
}

DemonstrationFrames demonstration_frames_from_json(const json::Value& v,
                                                   const DemonstrationSet& demos) {
  check_header(v, demos.manifold);
  const json::Value& list = v["demonstrations"];
  if (!list.is_array()) throw list.error("expected a list of {\"demo\", \"frames\"}");
  std::unordered_map<std::string, const json::Value*> by_label;
  for (const json::Value& d : list.as_array()) {
    const std::string label = d["demo"].string();
    if (!by_label.emplace(label, &d).second)
      throw d["demo"].error("demonstration '" + label + "' is listed twice");
  }
  DemonstrationFrames out;
  for (const Demonstration& d : demos.demos) {
    const auto it = by_label.find(d.label);
    if (it == by_label.end())
      throw list.error("no frames for demonstration '" + d.label + "' of " + demos.source);
    out.push_back(frame_list((*it->second)["frames"], demos.manifold));
    if (out.back().size() != out.front().size())
      throw (*it->second)["frames"].error(
          std::to_string(out.back().size()) + " frames, where demonstration '" +
          demos.demos.front().label + "' has " + std::to_string(out.front().size()));
    by_label.erase(it);
  }
  if (!by_label.empty())
    throw by_label.begin()->second->error("demonstration '" + by_label.begin()->first +
                                          "' is not in " + demos.source);
  return out;
}

DemonstrationFrames read_demonstration_frames(const std::string& path,
                                              const DemonstrationSet& demos) {
  const json::Value v = located_parse(path);
  try {
    return demonstration_frames_from_json(v, demos);
  } catch (const json::TypeError& e) {
    throw json::TypeError(json::located(path, e), e.line);
  }
}

json::Value frames_json(const std::vector<TaskParameters<Manifold>>& frames) {
  json::Value out = header(frames.front().manifold());
  out.set("frames", frames_array(frames));
  return out;
}

json::Value demonstration_frames_json(const DemonstrationSet& demos,
                                      const DemonstrationFrames& frames) {
  json::Value out = header(demos.manifold);
  json::Value list = json::Value::Array{};
  for (std::size_t d = 0; d < demos.demos.size(); ++d) {
    json::Value e = json::Value::Object{};
    e.set("demo", demos.demos[d].label);
    e.set("frames", frames_array(frames.at(d)));
    list.push_back(std::move(e));
  }
  out.set("demonstrations", std::move(list));
  return out;
}

}  // namespace riemlab::learn
