// Frames files (learn::read_frames and friends, engine/learn/frames_file.hpp): the task
// parameters (A, b) of a new situation, for Model.reproduce and TpGmm.reproduce, and those of
// every demonstration, for riemlab.fit(..., frames=) (docs/python.md, "Your own demonstrations").
// Read and written by the engine, with its checks and messages.
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/learn/frames_file.hpp"
#include "python/src/learn_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

py::list read_situation(py::handle path, py::handle manifold) {
  const std::string file = read_path(path, "path");
  const Manifold m = read_manifold(manifold, "manifold");
  const std::vector<TaskParameters<Manifold>> frames = [&] {
    py::gil_scoped_release release;
    return learn::read_frames(file, m);
  }();
  return frame_objects(frames);
}

py::list read_per_demonstration(py::handle path, py::handle demonstrations) {
  const PyDemonstrations& demos = read_demonstrations_arg(demonstrations, "demonstrations");
  const std::string file = read_path(path, "path");
  const learn::DemonstrationFrames frames = [&] {
    py::gil_scoped_release release;
    return learn::read_demonstration_frames(file, *demos.set);
  }();
  py::list out;
  for (const auto& f : frames) out.append(frame_objects(f));
  return out;
}

// The manifold of a list of frames (they are checked to share it).
Manifold manifold_of(py::handle frames) {
  if (!py::isinstance<py::sequence>(frames) || py::isinstance<py::str>(frames) ||
      py::len(frames) == 0 || !py::isinstance<PyTaskParameters>(frames[py::int_(0)]))
    throw py::type_error("frames: expected a non-empty list of riemlab.TaskParameters, got " +
                         py::repr(frames).cast<std::string>());
  return frames[py::int_(0)].cast<const PyTaskParameters&>().parameters->manifold();
}

void write_situation(py::handle path, py::handle frames) {
  const std::string file = read_path(path, "path");
  const std::vector<TaskParameters<Manifold>> f =
      read_frame_list(frames, manifold_of(frames), "frames");
  const json::Value v = learn::frames_json(f);
  py::gil_scoped_release release;
  json::write_file_atomically(file, json::dump(v) + "\n");
}

void write_per_demonstration(py::handle path, py::handle demonstrations, py::handle frames) {
  const std::string file = read_path(path, "path");
  const PyDemonstrations& demos = read_demonstrations_arg(demonstrations, "demonstrations");
  if (py::isinstance<py::str>(frames) || py::hasattr(frames, "__fspath__"))
    throw py::type_error("frames: expected, per demonstration, a list of riemlab.TaskParameters");
  const learn::DemonstrationFrames f = read_demonstration_frames_arg(frames, *demos.set, "frames");
  const json::Value v = learn::demonstration_frames_json(*demos.set, f);
  py::gil_scoped_release release;
  json::write_file_atomically(file, json::dump(v) + "\n");
}

}  // namespace

void bind_frames_file(py::module_& m) {
  m.def("read_frames", &read_situation, "path"_a, "manifold"_a,
        "The frames of a new situation from a frames file ({\"format\": \"riemlab-frames\", "
        "\"version\": 1, \"manifold\", \"frames\": [{\"A\", \"b\"}, ...]}, what `riemlab "
        "reproduce --frames` reads): a list of riemlab.TaskParameters on `manifold`. Raises "
        "riemlab.JsonError naming the member (wrong format, version or manifold, a matrix of the "
        "wrong size, b off the manifold, A singular).");
  m.def("read_demonstration_frames", &read_per_demonstration, "path"_a, "demonstrations"_a,
        "The frames of every demonstration of a riemlab.Demonstrations from a frames file "
        "(\"demonstrations\": [{\"demo\": label, \"frames\": [...]}, ...], what `riemlab fit "
        "--frames` reads), matched by label: a list, per demonstration in its order, of lists of "
        "riemlab.TaskParameters.");
  m.def("write_frames", &write_situation, "path"_a, "frames"_a,
        "Writes a new situation's frames (a list of riemlab.TaskParameters) as a frames file.");
  m.def("write_demonstration_frames", &write_per_demonstration, "path"_a, "demonstrations"_a,
        "frames"_a,
        "Writes the frames of every demonstration (per demonstration, a list of "
        "riemlab.TaskParameters) as a frames file riemlab fit --frames reads.");
}

}  // namespace riemlab::python
