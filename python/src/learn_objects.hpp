// The Python-facing objects of a user's own data (docs/python.md, "Your own demonstrations"):
// riemlab.Demonstrations holds the engine's learn::DemonstrationSet, riemlab.Model its
// learn::Model (engine/learn/: the demonstrations CSV, the model and frames files, the fit by
// BIC). Every file is read and written by the engine's own readers and writers, so Python and the
// `riemlab` program accept and refuse the same files with the same messages.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/learn/demonstrations.hpp"
#include "engine/learn/fit.hpp"
#include "engine/learn/model_file.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {

// riemlab.Demonstrations (immutable).
struct PyDemonstrations {
  std::shared_ptr<const learn::DemonstrationSet> set;
};

// riemlab.Model: a GMM, or one GMM per frame of a task-parameterized model, with how it was made.
struct PyModel {
  std::shared_ptr<const learn::Model> model;
};

// ---- Helpers (learn_arguments.cpp) -------------------------------------------------------------

// A file name: a str, bytes or an os.PathLike, as the bytes os.fsencode gives the file system;
// TypeError naming `name` for anything else, ValueError for an empty name or a NUL character.
std::string read_path(py::handle value, const char* name);

// None, a riemlab.Manifold or a manifold's name ("R1xR3xS3"; DimensionError naming it).
std::optional<Manifold> read_optional_manifold(py::handle value, const char* name);
Manifold read_manifold(py::handle value, const char* name);

// The riemlab.Demonstrations `value` (TypeError naming `name` otherwise).
const PyDemonstrations& read_demonstrations_arg(py::handle value, const char* name);

// The frames of every demonstration of `demos`: a frames file (a path: the engine's
// read_demonstration_frames) or a list with, per demonstration, a list of riemlab.TaskParameters
// (all the same number, on the demonstrations' manifold).
learn::DemonstrationFrames read_demonstration_frames_arg(py::handle value,
                                                         const learn::DemonstrationSet& demos,
                                                         const char* name);

// A list of riemlab.TaskParameters on m (at least one).
std::vector<TaskParameters<Manifold>> read_frame_list(py::handle value, const Manifold& m,
                                                      const std::string& name);

// A Python list of riemlab.TaskParameters.
py::list frame_objects(const std::vector<TaskParameters<Manifold>>& frames);

// riemlab.GMM objects for a model's GMMs, each with its EM report when the model has it.
py::list gmm_objects_of(const learn::Model& model);

// The model's provenance (its file's "em", "fit", "data", ... members) as a dict.
py::dict model_info(const learn::Model& model);

// Fills the "data" part of a model's provenance from the demonstrations it was fitted to.
void describe_data(learn::ModelInfo& info, const learn::DemonstrationSet& demos);

// A set built from numpy arrays (riemlab.Demonstrations(manifold, demonstrations, columns)), checked
// by the engine's CSV reader (demonstrations_input.cpp).
learn::DemonstrationSet demonstrations_from_python(const Manifold& m, py::handle demos,
                                                   py::handle columns);

// ---- The classes and functions, by area ---------------------------------------------------------

void bind_demonstrations(py::module_& m);  // bind_demonstrations.cpp
void bind_model_file(py::module_& m);      // bind_model_file.cpp
void bind_frames_file(py::module_& m);     // bind_frames_file.cpp
void bind_fit(py::module_& m);             // bind_fit.cpp
void add_model_file(py::class_<PyGmm>& cls);  // bind_model_file.cpp: GMM.save, GMM.load

}  // namespace riemlab::python
