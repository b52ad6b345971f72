// Frames of reference as task parameters (A, b) (eqs. 26-27), in JSON (docs/data-format.md,
// "Frames"): those of every demonstration, for fitting a task-parameterized model, and a new
// situation's, for reproducing it.
//
//   {"format": "riemlab-frames", "version": 1, "manifold": "R1xR3xS3",
//    "demonstrations": [{"demo": "a", "frames": [{"A": [[...]], "b": [...]}, ...]}, ...]}
//   {"format": "riemlab-frames", "version": 1, "manifold": "R1xR3xS3",
//    "frames": [{"A": [[...]], "b": [...]}, ...]}
//
// A is d x d (a linear map of the tangent space at the origin e, eq. 26), b a point.
#pragma once

#include <string>
#include <vector>

#include "engine/io/json.hpp"
#include "engine/learn/demonstrations.hpp"
#include "engine/learn/fit.hpp"

namespace riemlab::learn {

// The frames of one situation. Throws json::TypeError naming the member (wrong format, version
// or manifold, a matrix of the wrong size) and the engine's errors at their member (b off the
// manifold, A singular).
std::vector<TaskParameters<Manifold>> frames_from_json(const json::Value& v, const Manifold& m);
std::vector<TaskParameters<Manifold>> read_frames(const std::string& path, const Manifold& m);

// The frames of every demonstration of `demos`, in its order (matched by label): each must have
// frames, all the same number.
DemonstrationFrames demonstration_frames_from_json(const json::Value& v,
                                                   const DemonstrationSet& demos);
DemonstrationFrames read_demonstration_frames(const std::string& path,
                                              const DemonstrationSet& demos);

json::Value frames_json(const std::vector<TaskParameters<Manifold>>& frames);
json::Value demonstration_frames_json(const DemonstrationSet& demos,
                                      const DemonstrationFrames& frames);

}  // namespace riemlab::learn
