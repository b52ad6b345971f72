// Arguments and results shared by the bindings of a user's own data (learn_objects.hpp).
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/learn/frames_file.hpp"
#include "python/src/json_objects.hpp"
#include "python/src/learn_objects.hpp"

namespace riemlab::python {

std::string read_path(py::handle value, const char* name) {
  if (!py::isinstance<py::str>(value) && !py::isinstance<py::bytes>(value) &&
      !py::hasattr(value, "__fspath__"))
    throw py::type_error(std::string(name) + ": expected a file name (str or os.PathLike), got " +
                         py::repr(value).cast<std::string>());
  // os.fsencode: the bytes the file system sees (a str with undecodable bytes included).
  const std::string path =
      py::module_::import("os").attr("fsencode")(value).cast<py::bytes>().cast<std::string>();
  if (path.empty()) throw py::value_error(std::string(name) + ": an empty file name");
  if (path.find('\0') != std::string::npos)
    throw py::value_error(std::string(name) + ": the file name holds a NUL character");
  return path;
}

std::optional<Manifold> read_optional_manifold(py::handle value, const char* name) {
  if (value.is_none()) return std::nullopt;
  if (py::isinstance<PyManifold>(value)) return value.cast<const PyManifold&>().manifold;
  if (py::isinstance<py::str>(value)) return Manifold::parse(value.cast<std::string>());
  throw py::type_error(std::string(name) + ": expected a riemlab.Manifold or a manifold's name "
                       "(e.g. 'R1xR3xS3'), got " + py::repr(value).cast<std::string>());
}

Manifold read_manifold(py::handle value, const char* name) {
  if (value.is_none())
    throw py::type_error(std::string(name) + ": expected a riemlab.Manifold or a manifold's "
                         "name (e.g. 'R1xR3xS3'), got None");
  return *read_optional_manifold(value, name);
}

const PyDemonstrations& read_demonstrations_arg(py::handle value, const char* name) {
  if (!py::isinstance<PyDemonstrations>(value))
    throw py::type_error(std::string(name) + ": expected a riemlab.Demonstrations "
                         "(riemlab.read_demonstrations(path)), got " +
                         py::repr(value).cast<std::string>());
  return value.cast<const PyDemonstrations&>();
}

std::vector<TaskParameters<Manifold>> read_frame_list(py::handle value, const Manifold& m,
                                                      const std::string& name) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value))
    throw py::type_error(name + ": expected a list of riemlab.TaskParameters, got " +
                         py::repr(value).cast<std::string>());
  std::vector<TaskParameters<Manifold>> out;
  for (py::handle f : py::reinterpret_borrow<py::sequence>(value)) {
    const std::string at = name + "[" + std::to_string(out.size()) + "]";
    if (!py::isinstance<PyTaskParameters>(f))
      throw py::type_error(at + ": expected a riemlab.TaskParameters, got " +
                           py::repr(f).cast<std::string>());
    out.push_back(*f.cast<const PyTaskParameters&>().parameters);
    if (!(out.back().manifold() == m))
      throw DimensionError(at + ": task parameters on " + out.back().manifold().key() +
                           " for " + m.key());
  }
  if (out.empty()) throw DimensionError(name + ": no frames");
  return out;
}

learn::DemonstrationFrames read_demonstration_frames_arg(py::handle value,
                                                         const learn::DemonstrationSet& demos,
                                                         const char* name) {
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) ||
      py::hasattr(value, "__fspath__")) {
    const std::string path = read_path(value, name);
    py::gil_scoped_release release;
    return learn::read_demonstration_frames(path, demos);
  }
  if (!py::isinstance<py::sequence>(value))
    throw py::type_error(std::string(name) + ": expected a frames file or, per demonstration, a "
                         "list of riemlab.TaskParameters; got " +
                         py::repr(value).cast<std::string>());
  const auto list = py::reinterpret_borrow<py::sequence>(value);
  if (list.size() != demos.demos.size())
    throw DimensionError(std::string(name) + ": frames for " + std::to_string(list.size()) +
                         " demonstrations, " + std::to_string(demos.demos.size()) + " in " +
                         demos.source);
  learn::DemonstrationFrames out;
  for (std::size_t d = 0; d < list.size(); ++d) {
    out.push_back(read_frame_list(list[d], demos.manifold, name + ("[" + std::to_string(d) + "]")));
    if (out.back().size() != out.front().size())
      throw DimensionError(std::string(name) + "[" + std::to_string(d) + "]: " +
                           std::to_string(out.back().size()) + " frames, where demonstration '" +
                           demos.demos.front().label + "' has " +
                           std::to_string(out.front().size()));
  }
  return out;
}

py::list frame_objects(const std::vector<TaskParameters<Manifold>>& frames) {
  py::list out;
  for (const TaskParameters<Manifold>& f : frames)
    out.append(PyTaskParameters{std::make_shared<const TaskParameters<Manifold>>(f)});
  return out;
}

py::list gmm_objects_of(const learn::Model& model) {
  const learn::ModelInfo& info = model.info;
  py::list out;
  for (std::size_t j = 0; j < model.frames.size(); ++j) {
    std::optional<EmReport> report;
    if (j < info.frame_em.size())
      report = info.frame_em[j];
    else if (j == 0)
      report = info.em;
    out.append(PyGmm{std::make_shared<const Gmm<Manifold>>(model.frames[j]), std::move(report)});
  }
  return out;
}

py::dict model_info(const learn::Model& model) {
  py::dict all = to_python(learn::to_json(model));
  py::dict out;
  for (auto [key, value] : all) {
    const std::string k = key.cast<std::string>();
    if (k != "format" && k != "version" && k != "manifold" && k != "priors" && k != "means" &&
        k != "covariances" && k != "frames")
      out[key] = value;
  }
  return out;
}

void describe_data(learn::ModelInfo& info, const learn::DemonstrationSet& demos) {
  info.data_file = demos.source;
  info.demonstrations = static_cast<int>(demos.demos.size());
  info.samples = demos.samples();
  info.sign_flips = demos.sign_flips;
}

}  // namespace riemlab::python
