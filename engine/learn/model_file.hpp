// The model file (docs/model-format.md): a GMM fitted to demonstrations, or one GMM per frame of
// a task-parameterized model, with the EM report and where the data came from, as JSON that any
// front end reads (riemlab fit / reproduce / show / gui, Python's GMM.load, a C++ controller).
//
//   {"format": "riemlab-gmm", "version": 1, "manifold": "R1xR3xS3",
//    "priors": [K numbers], "means": [K flat ambient points],
//    "covariances": [K d x d matrices in the tangent basis of eq. 5 at each mean],
//    "em": {...}, "fit": {...}, "data": {...}}
//
// A task-parameterized model has "format": "riemlab-tpgmm" and "frames": [one {"priors",
// "means", "covariances"} per frame, each in its frame's local coordinates (Sec. III-D)].
// Numbers are written in the shortest form that reads back to the same double: a model saved
// and loaded is the same model, bit for bit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/json.hpp"
#include "engine/mixture/em.hpp"
#include "engine/mixture/gmm.hpp"

namespace riemlab::learn {

inline constexpr int kModelVersion = 1;
// At most this many components per GMM and frames per model.
inline constexpr int kMaxComponents = 1000;
inline constexpr int kMaxFrames = 64;

// How a model was made: written to the file, read back as it was (nothing here changes the
// model's numbers).
struct ModelInfo {
  std::optional<EmReport> em;            // of the kept fit (of frame 0's for a TP-GMM)
  std::vector<EmReport> frame_em;        // a TP-GMM: every frame's
  std::string init;                      // "time" or "kmeans++"
  std::uint64_t seed = 0;
  std::optional<Regularization> regularization;
  std::vector<std::pair<int, double>> bic;  // (K, BIC) of every K tried
  std::string data_file;
  int demonstrations = 0;
  long long samples = 0;
  int sign_flips = 0;
  std::string command;                   // the command line that made it
};

struct Model {
  std::vector<Gmm<Manifold>> frames;  // one for a GMM, one per frame for a TP-GMM
  bool task_parameterized = false;
  ModelInfo info;

  const Manifold& manifold() const { return frames.front().manifold(); }
  const Gmm<Manifold>& gmm() const { return frames.front(); }
};

json::Value to_json(const Model& model);
// Throws json::TypeError naming the member (a wrong format or version, a manifold the engine
// does not know, sizes that do not fit it), and the engine's errors for values a GMM refuses.
Model model_from_json(const json::Value& v);

// Writes atomically (never replacing a link, a device or a folder); reads at most 16 MiB.
void write_model(const std::string& path, const Model& model);
Model read_model(const std::string& path);

}  // namespace riemlab::learn
