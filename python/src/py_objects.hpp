// The Python-facing objects of the module (what each Python class holds) and the helpers the
// binding files share. Each bind_*.cpp defines the classes of one area on the module.
//
// Every object holds the run-time engine's own value: a riemlab::Manifold (any product of R^n,
// S^2, S^3, engine/manifold/manifold.hpp), Gaussian<Manifold>, Gmm<Manifold>, Gmr<Manifold>,
// TaskParameters<Manifold>, TpGmm<Manifold>. The engine is compiled once for all manifolds, so
// the module has no list of them (docs/python.md, "Supported manifolds"); every number is the
// engine's, bit for bit.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/gaussian/condition.hpp"
#include "engine/gaussian/gaussian.hpp"
#include "engine/mixture/em.hpp"
#include "engine/mixture/gmr.hpp"
#include "engine/mixture/tpgmm.hpp"
#include "python/src/arrays.hpp"

namespace riemlab::python {

namespace py = pybind11;

// Immutable engine objects, shared between Python objects (a batch and the Gaussians taken from
// it) without copies.
using GaussianPtr = std::shared_ptr<const Gaussian<Manifold>>;
using GmmPtr = std::shared_ptr<const Gmm<Manifold>>;

// riemlab.Manifold.
struct PyManifold {
  Manifold manifold;
};

// riemlab.Gaussian, with the report of the loop that produced it, if any.
struct PyGaussian {
  GaussianPtr gaussian;
  std::optional<ConvergenceReport> report;
  std::optional<std::vector<double>> responsibilities;  // a GMR prediction's h_i (eq. 21)
};

// riemlab.Gaussians: a sequence of Gaussians on one manifold (conditionals at many inputs, GMR
// predictions, a TP-GMM reproduction), with their reports and, for GMR, the responsibilities.
struct PyGaussians {
  Manifold manifold;
  std::vector<GaussianPtr> gaussians;
  std::vector<ConvergenceReport> reports;             // empty or one per Gaussian
  std::vector<std::vector<double>> responsibilities;  // empty or one row per Gaussian
};

// riemlab.GMM, with the EM report when it was fitted.
struct PyGmm {
  GmmPtr gmm;
  std::optional<EmReport> report;
};

// riemlab.Gmr: a GMR prepared from a GMM for the input factors `inputs`.
struct PyGmr {
  std::shared_ptr<const Gmr<Manifold>> gmr;
  std::vector<int> inputs;
};

struct PyTaskParameters {
  std::shared_ptr<const TaskParameters<Manifold>> parameters;
};

// riemlab.TpGmm: one GMM per frame and the input factors (riemlab::TpGmm<Manifold>).
struct PyTpGmm {
  std::shared_ptr<const TpGmm<Manifold>> model;
  std::vector<int> inputs;
};

// riemlab.Reproduction: what TpGmm.reproduce returns (riemlab::TpGmm<Manifold>::Reproduction).
struct PyReproduction {
  std::vector<PyGmm> global_models;    // [frame]
  std::vector<PyGaussians> frame_gmr;  // [frame], one Gaussian per input
  PyGaussians product;                 // one Gaussian per input
};

// ---- Shared helpers (bind_common.cpp) ---------------------------------------------------------

// The factor indices `value` names (an int or a sequence of ints) on m, in increasing order, each
// once, at least one; otherwise an error naming the argument `name` and the factors of m.
std::vector<int> read_factors(py::handle value, const Manifold& m, const char* name);

// The input factors of a conditioning or a regression (read_factors), leaving at least one factor
// as the output; `operation` names it in the error.
std::vector<int> read_inputs(py::handle value, const Manifold& m, const char* operation);

// "0 (R1), 1 (S2)": the factors of m, for messages.
std::string factor_list(const Manifold& m);

// "points of S2", "tangent vectors of R1xS2", "a point of R1xS2", for array messages.
std::string points_of(const Manifold& m);
std::string tangents_of(const Manifold& m);
std::string a_point_of(const Manifold& m);

// Options read from keyword arguments.
GaussNewtonOptions gauss_newton(double tolerance, int max_iterations, bool raise);
Regularization read_regularization(py::handle value, const char* name);
int read_threads(py::handle threads);

// The Python list `value` of riemlab.Gaussian, all on one manifold (DimensionError otherwise);
// the pointers stay valid while `keep` lives (also while the GIL is released).
std::vector<const Gaussian<Manifold>*> read_gaussians(py::handle value, const char* name,
                                                      std::vector<GaussianPtr>& keep);

// A Python object for an engine result.
PyGaussian gaussian_object(Gaussian<Manifold>&& g);
PyGaussian gaussian_object(Estimate<Manifold>&& e);

// A Gaussians batch from estimates / GMR answers, on the manifold m.
PyGaussians to_batch(const Manifold& m, std::vector<Estimate<Manifold>>&& estimates);
PyGaussians to_batch(const Manifold& m, std::vector<GmrResult<Manifold>>&& answers);

// One Python object per result: a Gaussian when the input was a single row, else the batch.
py::object single_or_batch(PyGaussians&& batch, bool single);

// ---- The classes and functions, by area ---------------------------------------------------------

void bind_manifolds(py::module_& m);        // bind_manifolds.cpp
void bind_reports(py::module_& m);          // bind_reports.cpp
void bind_gaussian(py::module_& m);         // bind_gaussian.cpp
void bind_gaussian_batch(py::module_& m);   // bind_gaussian_batch.cpp
void bind_products(py::module_& m);         // bind_estimates.cpp
void bind_gmm(py::module_& m);              // bind_gmm.cpp
void bind_gmr(py::module_& m);              // bind_gmr.cpp
void bind_task_parameters(py::module_& m);  // bind_task_parameters.cpp
void bind_tpgmm(py::module_& m);            // bind_tpgmm.cpp
void bind_toy(py::module_& m);              // bind_toy.cpp
void bind_tracking(py::module_& m);         // bind_tracking.cpp
void bind_figures(py::module_& m);          // bind_figures.cpp

}  // namespace riemlab::python
