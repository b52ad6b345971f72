#include "scenes/figures/figure_config.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "scenes/camera_json.hpp"
#include "scenes/figures/framing.hpp"
#include "scenes/scene_limits.hpp"
#include "engine/io/assets.hpp"

namespace riemlab::figures {

std::filesystem::path default_figure_dir() { return io::assets_dir() / "figures"; }

void check_figure_config(const json::Value& config, std::string_view name,
                         const std::string& source) {
  if (!config.is_object())
    throw json::TypeError(source + ": a scene file is a JSON object");
  const std::string kind = config["kind"].string();
  if (kind != "figure")
    throw json::TypeError(source + ": kind is '" + kind + "', expected 'figure'");
  const std::string figure = config["figure"].string();
  if (figure != name)
    throw json::TypeError(source + ": figure is '" + figure + "', expected '" + std::string(name) + "'");
  if (!config["parameters"].is_object())
    throw json::TypeError(source + ": parameters must be an object");
}

json::Value load_figure_config(const std::filesystem::path& dir, std::string_view name) {
  const std::string path = (dir / (std::string(name) + ".json")).string();
  json::Value config = json::parse_file(path);
  try {
    check_figure_config(config, name, path);
  } catch (const json::TypeError& e) {
    throw json::TypeError(json::located(path, e), e.line);
  }
  return config;
}

namespace {

// Every array of three numbers under `v` (the points of S^2 a configuration gives, as written).
void collect_points(const json::Value& v, std::vector<const json::Value*>& points) {
  if (v.is_array() && v.size() == 3 &&
      std::all_of(v.as_array().begin(), v.as_array().end(), [](const json::Value& x) { return x.is_number(); })) {
    points.push_back(&v);
  } else if (v.is_array()) {
    for (const json::Value& item : v.as_array()) collect_points(item, points);
  } else if (v.is_object()) {
    for (const auto& [key, member] : v.as_object()) collect_points(member, points);
  }
}

Eigen::Vector3d direction(const json::Value& v) {
  const Eigen::Vector3d x(v.at(0).as_number(), v.at(1).as_number(), v.at(2).as_number());
  return x.norm() > 0.0 ? Eigen::Vector3d(x / x.norm()) : x;
}

// The engine names the points of a cut-locus error as it received them, normalised: a user who
// wrote [0, 0, 2] reads (0, 0, 1). This names, as written in the file, the configuration's points
// that are antipodal to each other or to the origin of S^2's tangent bases, the north pole.
std::string antipodal_points_as_written(const json::Value& config) {
  std::vector<const json::Value*> points;
  if (const json::Value* parameters = config.find("parameters")) collect_points(*parameters, points);
  const auto written = [](const json::Value& v) { return v.path() + " = " + json::dump(v, -1); };
  constexpr double kAntipodal = 1e-9;  // 1 + cos(angle): within ~4e-5 rad of the antipode
  std::vector<std::string> pairs;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d a = direction(*points[i]);
    for (std::size_t j = 0; j < i; ++j) {
      if (1.0 + a.dot(direction(*points[j])) < kAntipodal)
        pairs.push_back(written(*points[i]) + " is the antipode of " + written(*points[j]));
    }
    if (1.0 + a.z() < kAntipodal)
      pairs.push_back(written(*points[i]) + " is the south pole, the antipode of the origin");
  }
  std::string note;
  for (const std::string& pair : pairs) note += (note.empty() ? " (as written in the file: " : "; ") + pair;
  return note.empty() ? note : note + ")";
}

// The line a value was read from, where json::Value records it; 0 where it does not.
template <class V>
std::size_t line_of(const V& v) {
  if constexpr (requires { v.line(); }) {
    return static_cast<std::size_t>(v.line());
  } else {
    return 0;
  }
}

// "<source>:<line>: " or "<source>: ".
std::string place(const std::string& source, const json::Value& v) {
  const std::size_t line = line_of(v);
  std::string out = source;  // (appended in steps: GCC 12 warns -Wstringop-overflow on ":" + ...)
  if (line > 0) {
    out += ':';
    out += std::to_string(line);
  }
  out += ": ";
  return out;
}

// Which members of which objects a builder looked up (found or not), in the order it did.
class KeyLog final : public json::LookupObserver {
 public:
  KeyLog() : previous_(json::observe_lookups(this)) {}
  ~KeyLog() { json::observe_lookups(previous_); }
  KeyLog(const KeyLog&) = delete;
  KeyLog& operator=(const KeyLog&) = delete;

  void looked_up(const json::Value& object, std::string_view key, bool found) override {
    std::vector<std::string>& keys = keys_[&object];
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.emplace_back(key);
    if (!found) {
      last_missing_ = &object;
      last_missing_key_ = key;
    }
  }

  // The keys looked up in `object`, or nullptr if it was never looked into.
  const std::vector<std::string>* keys_of(const json::Value& object) const {
    const auto it = keys_.find(&object);
    return it == keys_.end() ? nullptr : &it->second;
  }
  // The object and key of the last lookup that found nothing.
  const json::Value* last_missing() const { return last_missing_; }
  const std::string& last_missing_key() const { return last_missing_key_; }

 private:
  std::unordered_map<const json::Value*, std::vector<std::string>> keys_;
  const json::Value* last_missing_ = nullptr;
  std::string last_missing_key_;
  json::LookupObserver* previous_;
};

// Members of the top level that are not the builder's: check_figure_config reads them.
constexpr std::string_view kTopLevelKeys[] = {"kind", "figure", "description"};

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

// The members of `object` the builder never looked up, as messages, for an object it looked
// into (the top level always).
void unknown_keys_of(const json::Value& object, const KeyLog& log, bool top_level,
                     const std::string& source, std::vector<std::string>& out) {
  const std::vector<std::string>* used = log.keys_of(object);
  if (used == nullptr && !top_level) return;
  std::vector<std::string> allowed;
  if (top_level) allowed.assign(std::begin(kTopLevelKeys), std::end(kTopLevelKeys));
  if (used != nullptr) {
    for (const std::string& k : *used)
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) allowed.push_back(k);
  }
  // In a stable order (the builder's lookups can come in any order: function arguments).
  std::sort(allowed.begin() + (top_level ? std::ssize(kTopLevelKeys) : 0), allowed.end());
  for (const auto& [key, value] : object.as_object()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    out.push_back(place(source, value) + (top_level ? std::string() : object.path() + ": ") +
                  "unknown key '" + key + "'" + (top_level ? " at the top level" : "") +
                  "; allowed here: " + joined(allowed));
  }
}

// Edits (insertions, deletions, substitutions, swaps of neighbours) from a to b.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// For a build that failed on a missing key: the members of that object the builder did not look
// up that look like misspellings of it.
std::string misspellings(const json::Value& object, const std::string& missing, const KeyLog& log,
                         const std::string& source) {
  const std::vector<std::string>* used = log.keys_of(object);
  std::string out;
  for (const auto& [key, value] : object.as_object()) {
    if (used != nullptr && std::find(used->begin(), used->end(), key) != used->end()) continue;
    if (key.size() > 64 || edit_distance(key, missing) > std::max<std::size_t>(2, missing.size() / 4)) continue;
    out += '\n';  // (in steps: GCC 12 warns -Wrestrict on "\n" + std::string)
    out += place(source, value) + (object.path() == source ? "" : object.path() + ": ") +
           "unknown key '" + key + "': a misspelling of '" + missing + "'?";
  }
  return out;
}

// Every unknown key of the configuration, depth first, in the file's order.
void unknown_keys(const json::Value& v, const KeyLog& log, bool top_level,
                  const std::string& source, std::vector<std::string>& out) {
  if (v.is_object()) {
    unknown_keys_of(v, log, top_level, source, out);
    for (const auto& [key, member] : v.as_object()) unknown_keys(member, log, false, source, out);
  } else if (v.is_array()) {
    for (const json::Value& item : v.as_array()) unknown_keys(item, log, false, source, out);
  }
}

// A figure's parameters hold no array longer than scenes::kMaxFigureListLength: the builders'
// work grows with them (fig2a draws a basis and a geodesic per point).
void check_list_lengths(const json::Value& v, const std::string& source) {
  if (v.is_array()) {
    if (v.size() > static_cast<std::size_t>(scenes::kMaxFigureListLength))
      throw json::TypeError(place(source, v) + v.path() + ": " + std::to_string(v.size()) +
                            " elements, at most " + std::to_string(scenes::kMaxFigureListLength) +
                            " in a figure's parameters");
    for (const json::Value& item : v.as_array()) check_list_lengths(item, source);
  } else if (v.is_object()) {
    for (const auto& [key, member] : v.as_object()) check_list_lengths(member, source);
  }
}

}  // namespace

void finish_figure(Figure& figure, Framing framing) {
  if (figure.framing && framing == Framing::frame)
    frame_panels(figure, figure.framing->panels, figure.framing->same_area);
  json::Value cameras;
  for (const render::Scene& panel : figure.panels) cameras.push_back(scenes::camera_to_json(panel.camera));
  figure.numbers.set("cameras", std::move(cameras));
}

std::unique_ptr<FigureParameters> read_figure(const FigureEntry& entry, const json::Value& config,
                                              const std::string& source) {
  if (const json::Value* p = config.is_object() ? config.find("parameters") : nullptr) {
    check_list_lengths(*p, source);
  }
  KeyLog log;  // not const: the lookups it observes change it
  std::unique_ptr<FigureParameters> parameters;
  try {
    parameters = entry.read(config);
  } catch (const std::exception& e) {
    // "<file>:<line>: <path>: <problem>": the GUI passes the figure's name as the source.
    std::string message = json::located(source, e);
    if (std::string_view(e.what()).find("antipode") != std::string_view::npos)
      message += antipodal_points_as_written(config);  // the points as the user wrote them
    // A key the reader missed where the file has one it does not know: likely a misspelling.
    const json::Value* object = log.last_missing();
    if (object != nullptr && std::string_view(e.what()).find("missing key '" + log.last_missing_key() + "'") !=
                                 std::string_view::npos) {
      message += misspellings(*object, log.last_missing_key(), log, source);
    }
    throw std::runtime_error(message);
  }
  std::vector<std::string> unknown;
  unknown_keys(config, log, true, source, unknown);
  if (!unknown.empty()) {
    std::string message;
    for (const std::string& u : unknown) message += (message.empty() ? "" : "\n") + u;
    throw json::TypeError(message);
  }
  return parameters;
}

Figure build_figure(const FigureParameters& parameters, const std::string& source, Framing framing) {
  Figure figure;
  try {
    figure = parameters.build();
    finish_figure(figure, framing);
  } catch (const std::exception& e) {
    throw std::runtime_error(json::located(source, e));
  }
  const std::string prefix = source == figure.name ? source : source + ": " + figure.name;
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    try {
      scenes::check_drawable(figure.panels[i], "panel " + std::to_string(i) + ": ");
    } catch (const std::exception& e) {
      throw std::runtime_error(prefix + ": the figure built is beyond what can be drawn: " + e.what());
    }
  }
  return figure;
}

void record_configuration(Figure& figure, const json::Value& config) {
  const json::Value* p = config.is_object() ? config.find("parameters") : nullptr;
  if (p == nullptr || !figure.numbers.is_object()) return;
  json::Value::Object& numbers = figure.numbers.as_object();
  const auto after = std::find_if(numbers.begin(), numbers.end(),
                                  [](const auto& member) { return member.first == "caption"; });
  numbers.insert(after == numbers.end() ? numbers.begin() : after + 1, {"configuration", *p});
}

Figure build_figure(const FigureEntry& entry, const json::Value& config, const std::string& source,
                    Framing framing) {
  const std::unique_ptr<FigureParameters> parameters = read_figure(entry, config, source);
  Figure figure;
  try {
    figure = build_figure(*parameters, source, framing);
  } catch (const std::exception& e) {
    if (std::string_view(e.what()).find("antipode") == std::string_view::npos) throw;
    throw std::runtime_error(e.what() + antipodal_points_as_written(config));
  }
  record_configuration(figure, config);
  return figure;
}

}  // namespace riemlab::figures
