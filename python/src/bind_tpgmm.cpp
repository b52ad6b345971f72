// riemlab.TpGmm (Sec. III-D, IV): one GMM per frame on any product, reproduced in new frames by
// the engine's TpGmm<Manifold> (engine/mixture/tpgmm.hpp); riemlab.Reproduction, what it returns.
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "engine/mixture/tpgmm.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

std::vector<Gmm<Manifold>> read_models(py::handle local_models) {
  if (!py::isinstance<py::sequence>(local_models) || py::isinstance<py::str>(local_models))
    throw py::type_error("local_models: expected a list of riemlab.GMM, one per frame");
  std::vector<Gmm<Manifold>> out;
  for (py::handle g : py::reinterpret_borrow<py::sequence>(local_models)) {
    const std::string at = "local_models[" + std::to_string(out.size()) + "]";
    if (!py::isinstance<PyGmm>(g))
      throw py::type_error(at + ": expected a riemlab.GMM, got " + py::repr(g).cast<std::string>());
    out.push_back(*g.cast<const PyGmm&>().gmm);
    if (!(out.back().manifold() == out.front().manifold()))
      throw DimensionError(at + ": a GMM on " + out.back().manifold().key() + " among GMMs on " +
                           out.front().manifold().key());
  }
  if (out.empty()) throw DataError("TpGmm: no frames");
  return out;
}

PyTpGmm make_tpgmm(py::handle local_models, py::handle inputs, double marginal_below,
                   bool parallel_transport, double tolerance, int max_iterations, bool raise,
                   bool product_parallel_transport) {
  std::vector<Gmm<Manifold>> local = read_models(local_models);
  std::vector<int> factors = read_inputs(inputs, local.front().manifold(), "TpGmm");
  const GaussNewtonOptions gn = gauss_newton(tolerance, max_iterations, raise);
  TpGmmOptions options;
  options.gmr = GmrOptions{ConditionOptions{gn, parallel_transport}, gn, marginal_below};
  options.product = gn;
  options.product_parallel_transport = product_parallel_transport;
  // The options (GMR's) checked now rather than at the first reproduction.
  (void)Gmr<Manifold>(local.front(), factors, options.gmr);
  return {std::make_shared<const TpGmm<Manifold>>(std::move(local), factors, options),
          std::move(factors)};
}

std::vector<TaskParameters<Manifold>> read_frames(py::handle frames, const TpGmm<Manifold>& t) {
  if (!py::isinstance<py::sequence>(frames) || py::isinstance<py::str>(frames))
    throw py::type_error("frames: expected a list of riemlab.TaskParameters, got " +
                         py::repr(frames).cast<std::string>());
  const Manifold& m = t.local_models().front().manifold();
  std::vector<TaskParameters<Manifold>> out;
  for (py::handle f : py::reinterpret_borrow<py::sequence>(frames)) {
    const std::string at = "frames[" + std::to_string(out.size()) + "]";
    if (!py::isinstance<PyTaskParameters>(f))
      throw py::type_error(at + ": expected a riemlab.TaskParameters, got " +
                           py::repr(f).cast<std::string>());
    out.push_back(*f.cast<const PyTaskParameters&>().parameters);
    if (!(out.back().manifold() == m))
      throw DimensionError(at + ": task parameters on " + out.back().manifold().key() +
                           " for a model on " + m.key());
  }
  if (out.size() != t.frames())
    throw DimensionError("TpGmm: " + std::to_string(out.size()) + " task parameters for " +
                         std::to_string(t.frames()) + " frames");
  return out;
}

std::vector<PyGmm> gmm_objects(std::vector<Gmm<Manifold>>&& models) {
  std::vector<PyGmm> out;
  for (Gmm<Manifold>& g : models)
    out.push_back({std::make_shared<const Gmm<Manifold>>(std::move(g)), std::nullopt});
  return out;
}

// riemlab::TpGmm<Manifold>::reproduce: the frames' GMMs moved by (26)-(27), GMR in each frame at
// every input (19-25), the product of the frames' Gaussians at every input (12-15).
PyReproduction tpgmm_reproduce(const PyTpGmm& self, py::handle frames, py::handle values) {
  const TpGmm<Manifold>& t = *self.model;
  const std::vector<TaskParameters<Manifold>> f = read_frames(frames, t);
  const FactorSplit split(t.local_models().front().manifold(), self.inputs);
  const Manifold& in = split.input();
  const RowsArg x = read_rows(values, "inputs", in.ambient_dim(), points_of(in) + " (the inputs)");
  TpGmm<Manifold>::Reproduction r = [&] {
    py::gil_scoped_release release;
    return t.reproduce(f, x.columns());
  }();
  PyReproduction out{
      gmm_objects(std::move(r.global_models)), {}, to_batch(split.output(), std::move(r.product))};
  for (auto& steps : r.frame_gmr)
    out.frame_gmr.push_back(to_batch(split.output(), std::move(steps)));
  return out;
}

std::vector<PyGmm> tpgmm_global_models(const PyTpGmm& self, py::handle frames) {
  return gmm_objects(self.model->global_models(read_frames(frames, *self.model)));
}

constexpr const char* kTpGmmDoc =
    R"doc(Task-parameterized GMM (Sec. III-D, IV): one GMM per frame, in that frame's local coordinates.

TpGmm(local_models, inputs): tpgmm_reproduce(frames, values) moves each frame's GMM by its task
parameters (26-27), runs GMR in every frame at every input (19-25), and multiplies the frames'
Gaussians at every input (12-15): riemlab::TpGmm<Manifold>::reproduce, the same numbers.
tolerance and max_iterations apply to every Gauss-Newton loop (conditioning, GMR mean, product).)doc";

}  // namespace

void bind_tpgmm(py::module_& m) {
  py::class_<PyReproduction>(
      m, "Reproduction",
      "What TpGmm.reproduce returns: the moved GMMs, GMR in every frame, and "
      "their product at every input (the reproduction).")
      .def_readonly("global_models", &PyReproduction::global_models,
                    "[frame]: the GMMs moved by (26)-(27).")
      .def_readonly("frame_gmr", &PyReproduction::frame_gmr,
                    "[frame]: riemlab.Gaussians, GMR at every input.")
      .def_readonly("product", &PyReproduction::product,
                    "riemlab.Gaussians: the product of the frames' Gaussians at every input.");
  py::class_<PyTpGmm>(m, "TpGmm", kTpGmmDoc)
      .def(py::init(&make_tpgmm), "local_models"_a, "inputs"_a, py::kw_only(),
           "marginal_below"_a = GmrOptions{}.marginal_below, "parallel_transport"_a = true, "tolerance"_a = 1e-10,
           "max_iterations"_a = 100, "raise_if_not_converged"_a = true,
           "product_parallel_transport"_a = true)
      .def_property_readonly("frames", [](const PyTpGmm& t) { return t.model->frames(); })
      .def_property_readonly(
          "local_models",
          [](const PyTpGmm& t) {
            return gmm_objects(std::vector<Gmm<Manifold>>(t.model->local_models()));
          })
      .def_readonly("inputs", &PyTpGmm::inputs)
      .def("global_models", &tpgmm_global_models, "frames"_a,
           "The frames' GMMs moved by their task parameters (26-27).")
      .def("reproduce", &tpgmm_reproduce, "frames"_a, "values"_a,
           "GMR in every frame at every input and the product of the frames' Gaussians (the "
           "reproduction): a riemlab.Reproduction.");
}

}  // namespace riemlab::python
