// riemlab.Model (learn::Model, engine/learn/model_file.hpp): the model file `riemlab fit` writes
// and `riemlab reproduce` reads, a GMM or a task-parameterized model (one GMM per frame), read
// and written by the engine (learn::read_model, write_model: every check and message is the
// engine's, and the numbers round trip bit for bit); riemlab.load_model; GMM.save and GMM.load;
// Model.reproduce, what `riemlab reproduce` runs (learn::reproduce). docs/python.md, "Your own
// demonstrations".
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/learn/frames_file.hpp"
#include "engine/learn/reproduce.hpp"
#include "python/src/json_objects.hpp"
#include "python/src/learn_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;
using learn::Model;

PyModel wrap(Model&& model) { return {std::make_shared<const Model>(std::move(model))}; }

// The GMMs of a model given as a riemlab.GMM (a GMM), a riemlab.TpGmm or a list of riemlab.GMM
// (one per frame: a task-parameterized model); the EM reports of the GMMs that have them.
Model model_of(py::handle models) {
  Model out{{}, true, {}};
  if (py::isinstance<PyGmm>(models)) {
    const PyGmm& g = models.cast<const PyGmm&>();
    out.frames.push_back(*g.gmm);
    out.task_parameterized = false;
    out.info.em = g.report;
    return out;
  }
  if (py::isinstance<PyTpGmm>(models)) {
    out.frames = models.cast<const PyTpGmm&>().model->local_models();
    return out;
  }
  if (!py::isinstance<py::sequence>(models) || py::isinstance<py::str>(models))
    throw py::type_error("models: expected a riemlab.GMM, a riemlab.TpGmm or a list of "
                         "riemlab.GMM (one per frame), got " +
                         py::repr(models).cast<std::string>());
  std::vector<EmReport> reports;
  for (py::handle g : py::reinterpret_borrow<py::sequence>(models)) {
    const std::string at = "models[" + std::to_string(out.frames.size()) + "]";
    if (!py::isinstance<PyGmm>(g))
      throw py::type_error(at + ": expected a riemlab.GMM, got " + py::repr(g).cast<std::string>());
    const PyGmm& gmm = g.cast<const PyGmm&>();
    out.frames.push_back(*gmm.gmm);
    if (gmm.report) reports.push_back(*gmm.report);
    if (!(out.frames.back().manifold() == out.frames.front().manifold()))
      throw DimensionError(at + ": a GMM on " + out.frames.back().manifold().key() +
                           " among GMMs on " + out.frames.front().manifold().key());
  }
  if (out.frames.empty()) throw DataError("models: no GMMs");
  if (out.frames.size() > static_cast<std::size_t>(learn::kMaxFrames))
    throw DataError("models: " + std::to_string(out.frames.size()) + " frames, at most " +
                    std::to_string(learn::kMaxFrames));
  if (reports.size() == out.frames.size()) {  // every frame's, or none (they pair by index)
    out.info.em = reports.front();
    out.info.frame_em = std::move(reports);
  }
  return out;
}

PyModel make_model(py::handle models, py::handle data, py::handle created_by) {
  Model out = model_of(models);
  if (!data.is_none()) describe_data(out.info, *read_demonstrations_arg(data, "data").set);
  if (!created_by.is_none()) {
    if (!py::isinstance<py::str>(created_by))
      throw py::type_error("created_by: expected a str, got " +
                           py::repr(created_by).cast<std::string>());
    out.info.command = created_by.cast<std::string>();
  }
  return wrap(std::move(out));
}

PyModel load_model(py::handle path) {
  const std::string file = read_path(path, "path");
  py::gil_scoped_release release;
  return wrap(learn::read_model(file));
}

void save_model(const PyModel& self, py::handle path) {
  const std::string file = read_path(path, "path");
  py::gil_scoped_release release;
  learn::write_model(file, *self.model);
}

std::vector<TaskParameters<Manifold>> situation(const Model& model, py::handle frames) {
  if (frames.is_none()) {
    if (model.task_parameterized)
      throw DataError("reproduce: a task-parameterized model: give the new situation's frames "
                      "(frames=, one riemlab.TaskParameters per frame, or a frames file)");
    return {};
  }
  if (py::isinstance<py::str>(frames) || py::isinstance<py::bytes>(frames) ||
      py::hasattr(frames, "__fspath__")) {
    const std::string file = read_path(frames, "frames");
    py::gil_scoped_release release;
    return learn::read_frames(file, model.manifold());
  }
  return read_frame_list(frames, model.manifold(), "frames");
}

// learn::reproduce: GMR at every input, or the product of the frames' GMRs (a TP-GMM).
py::object model_reproduce(const PyModel& self, py::handle values, py::handle frames,
                           py::handle inputs) {
  const Model& model = *self.model;
  const std::vector<int> factors = read_inputs(inputs, model.manifold(), "reproduce");
  const FactorSplit split(model.manifold(), factors);
  const Manifold& in = split.input();
  const RowsArg x = read_rows(values, "values", in.ambient_dim(), points_of(in) + " (the inputs)");
  const std::vector<TaskParameters<Manifold>> f = situation(model, frames);
  learn::Reproduction r = [&] {
    py::gil_scoped_release release;
    return learn::reproduce(model, factors, x.columns(), f);
  }();
  PyGaussians out{split.output(), {}, std::move(r.reports), {}};
  for (Eigen::Index s = 0; s < r.means.cols(); ++s)  // a Gaussian keeps an exact mean as it is
    out.gaussians.push_back(std::make_shared<const Gaussian<Manifold>>(
        split.output(), r.means.col(s), r.covariances[static_cast<std::size_t>(s)]));
  return single_or_batch(std::move(out), x.single);
}

py::object model_gmm(const PyModel& self) {
  if (self.model->task_parameterized)
    throw DataError("this is a task-parameterized model with " +
                    std::to_string(self.model->frames.size()) +
                    " frames: its GMMs (one per frame) are .gmms");
  return gmm_objects_of(*self.model)[0];
}

std::string model_repr(const Model& m) {
  return std::string("riemlab.Model(") + (m.task_parameterized ? "TP-GMM" : "GMM") + " on " +
         m.manifold().key() + ", K=" + std::to_string(m.gmm().size()) +
         (m.task_parameterized ? ", " + std::to_string(m.frames.size()) + " frames" : "") + ")";
}

PyGmm gmm_load(py::handle path) {
  const std::string file = read_path(path, "path");
  Model model = [&] {
    py::gil_scoped_release release;
    return learn::read_model(file);
  }();
  if (model.task_parameterized)
    throw json::TypeError(file + ": format: 'riemlab-tpgmm' is a task-parameterized model (" +
                          std::to_string(model.frames.size()) +
                          " frames, one GMM each): load it with riemlab.load_model");
  return {std::make_shared<const Gmm<Manifold>>(std::move(model.frames.front())), model.info.em};
}

void gmm_save(py::handle self, py::handle path, py::handle data, py::handle created_by) {
  save_model(make_model(self, data, created_by), path);
}

constexpr const char* kModelDoc =
    R"doc(A model file's content (docs/python.md; the engine's learn::Model): a GMM, or a task-parameterized model with one GMM per frame (Sec. III-D), and how it was made.

riemlab.load_model(path) reads the file `riemlab fit` writes; Model(models, data=None,
created_by=None) makes one from a riemlab.GMM, a riemlab.TpGmm or a list of riemlab.GMM (one per
frame), with `data` the riemlab.Demonstrations it was fitted to. save(path) writes the file
(numbers in the shortest form that reads back to the same double: load(save(m)) is m, bit for
bit). reproduce(values, frames=None, inputs=0) is what `riemlab reproduce` computes.)doc";

constexpr const char* kReproduceDoc =
    R"doc(What `riemlab reproduce` computes (learn::reproduce): at every input, GMR (eqs. 19-25) of a GMM or, for a task-parameterized model, the product of its frames' GMRs moved to the new situation (Sec. III-D).

values: points of the input factors (e.g. times (N,) for inputs=0). frames: for a TP-GMM, one
riemlab.TaskParameters per frame, or a frames file (riemlab-frames, as `reproduce --frames`).
Returns riemlab.Gaussians on the output factors (means, covariances, the reports of the mean's
or the product's loop), or one Gaussian for one input; the numbers equal the program's bit for
bit.)doc";

}  // namespace

void add_model_file(py::class_<PyGmm>& cls) {
  cls.def("save", &gmm_save, "path"_a, py::kw_only(), "data"_a = py::none(),
          "created_by"_a = py::none(),
          "Writes the model file riemlab reads (riemlab-gmm, version 1: docs/python.md), with this "
          "GMM's EM report and, given `data` (the riemlab.Demonstrations it was fitted to), where "
          "the data came from. riemlab.GMM.load reads it back bit for bit.")
      .def_static("load", &gmm_load, "path"_a,
                  "The GMM of a model file (`riemlab fit -o`, GMM.save), with its EM report. Raises "
                  "riemlab.JsonError naming the member for a wrong format, version, manifold or "
                  "size, riemlab.ParseError for malformed JSON, riemlab.IoError for a file that "
                  "cannot be read; a task-parameterized model is read by riemlab.load_model.");
}

void bind_model_file(py::module_& m) {
  py::class_<PyModel>(m, "Model", kModelDoc)
      .def(py::init(&make_model), "models"_a, py::kw_only(), "data"_a = py::none(),
           "created_by"_a = py::none())
      .def_property_readonly("task_parameterized",
                             [](const PyModel& s) { return s.model->task_parameterized; })
      .def_property_readonly("manifold",
                             [](const PyModel& s) { return PyManifold{s.model->manifold()}; })
      .def_property_readonly("gmm", &model_gmm, "The GMM (not for a task-parameterized model).")
      .def_property_readonly("gmms", [](const PyModel& s) { return gmm_objects_of(*s.model); },
                             "The GMMs: one, or one per frame in its local coordinates.")
      .def_property_readonly("info", [](const PyModel& s) { return model_info(*s.model); },
                             "How it was made: the file's 'em', 'fit', 'data', 'created_by', ...")
      .def("reproduce", &model_reproduce, "values"_a, "frames"_a = py::none(), py::kw_only(),
           "inputs"_a = 0, kReproduceDoc)
      .def("save", &save_model, "path"_a,
           "Writes the model file (atomically; never replacing a link, a device or a folder).")
      .def_static("load", &load_model, "path"_a, "riemlab.load_model(path).")
      .def("to_json", [](const PyModel& s) { return to_python(learn::to_json(*s.model)); },
           "The model file's content as a dict (what json.load gives for the file).")
      .def_static("from_json",
                  [](py::handle value) {
                    const json::Value v = from_python(value, "value", "<model>");
                    return wrap(learn::model_from_json(v));
                  },
                  "value"_a, "A model from a dict or JSON text (a model file's content).")
      .def("__repr__", [](const PyModel& s) { return model_repr(*s.model); });
  m.def("load_model", &load_model, "path"_a,
        "The model file `riemlab fit` writes (riemlab-gmm or riemlab-tpgmm, version 1) as a "
        "riemlab.Model. Raises riemlab.JsonError naming the member (wrong format, version, "
        "manifold, sizes), riemlab.ParseError (malformed JSON), riemlab.IoError (unreadable).");
}

}  // namespace riemlab::python
