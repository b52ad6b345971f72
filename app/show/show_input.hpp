// What `riemlab show` and the explorer's data mode draw a model from (docs/commands.md, "riemlab
// show"): the model file, and optionally the demonstrations it was fitted to, a reproduction, and
// for a task-parameterized model the frames of a new situation (Sec. III-D) or those of the
// demonstrations. The files are read and checked against each other here, so that a figure
// builder only draws.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/learn/demonstrations.hpp"
#include "engine/learn/fit.hpp"
#include "engine/learn/model_file.hpp"
#include "engine/learn/reproduce.hpp"

namespace riemlab::show {

struct ShowInput {
  learn::Model model;
  std::string model_source;  // the model file's path (the title names its file name)
  std::optional<learn::DemonstrationSet> data;
  // A TP-GMM: the demonstrations' own frames (its local data: Sec. III-D), or a new situation.
  learn::DemonstrationFrames demonstration_frames;
  std::vector<TaskParameters<Manifold>> frames;
  std::optional<learn::Reproduction> reproduction;
  std::string reproduction_source;  // "the file OUT.csv", "GMR on t over the data's range", ...
};

// The files of one figure, as named on the command line.
struct ShowFiles {
  std::string model;
  std::optional<std::string> data, manifold, reproduction, frames;
  std::vector<int> inputs{0};  // the input factors of a CSV reproduction (its columns in_*)
};

// Reads and checks every file: the data on the model's manifold, the frames (a new situation, or
// the demonstrations' when the file lists "demonstrations") for a TP-GMM only, a reproduction of
// this model's manifold. Throws json::TypeError, csv::ParseError, DataError or DimensionError
// naming the file and the value.
ShowInput read_show_input(const ShowFiles& files);

// The default reproduction when none is given (docs/commands.md): GMR of a GMM on its factor 0
// when it is R^1, at `steps` inputs evenly over the data's range (without data, over the
// components' means +-2 standard deviations); for a TP-GMM the same with the new situation's
// frames, and none without them. Returns nullopt when there is nothing to reproduce.
std::optional<learn::Reproduction> default_reproduction(const ShowInput& input, int steps,
                                                        std::string& source);

// A reproduction file written by `riemlab reproduce`: JSON (naming its manifold and inputs) or
// CSV (the columns in_*, mean_*, cov_i_j; `inputs` says which of the model's factors in_* are).
learn::Reproduction read_reproduction(const std::string& path, const Manifold& m,
                                      const std::vector<int>& inputs);

// The range of the model's factor `factor` (R^1) covered by the data, or by the components'
// means +-2 standard deviations without data: [low, high].
std::pair<double, double> input_range(const ShowInput& input, int factor);

}  // namespace riemlab::show
