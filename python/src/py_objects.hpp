// The Python-facing objects of the module (what each Python class holds) and the helpers the
// binding files share. Each bind_*.cpp defines the classes of one area on the module.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "engine/typed/gaussian.hpp"
#include "engine/typed/em.hpp"
#include "engine/typed/tpgmm.hpp"
#include "python/src/arrays.hpp"
#include "python/src/erased.hpp"

namespace riemlab::python {

namespace py = pybind11;

// riemlab.Manifold: one of the supported manifolds (they live as long as the process), or a
// product written with * that is not one (only its key: R(3) * S3 * S2 is R3xS3xS2 on the way to
// the supported R3xS3xS2xR1); using the latter raises the error listing what exists.
struct PyManifold {
  const ManifoldApi* api = nullptr;
  std::string key;  // when api is null
  const ManifoldApi& get() const;
  std::string name() const { return api ? api->key() : key; }
};
inline PyManifold manifold_object(const ManifoldApi& m) { return PyManifold{&m, {}}; }

// riemlab.Gaussian, with the report of the loop that produced it, if any.
struct PyGaussian {
  GaussianPtr gaussian;
  std::optional<ConvergenceReport> report;
  std::optional<std::vector<double>> responsibilities;  // a GMR prediction's h_i (eq. 21)
};

// riemlab.Gaussians: a sequence of Gaussians on one manifold (conditionals at many inputs, GMR
// predictions, a TP-GMM reproduction), with their reports and, for GMR, the responsibilities.
struct PyGaussians {
  const ManifoldApi* manifold = nullptr;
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
  GmrPtr gmr;
  GmmPtr gmm;
  std::vector<int> inputs;
};

struct PyTaskParameters {
  TaskParametersPtr parameters;
};

// riemlab.TpGmm: one GMM per frame, the input factors and the reproduction's options.
struct PyTpGmm {
  const ManifoldApi* manifold = nullptr;
  std::vector<GmmPtr> local;
  std::vector<int> inputs;
  unsigned mask = 0;
  TpGmmOptions options;
};

// riemlab.Reproduction: what TpGmm.reproduce returns (riemlab::TpGmm::Reproduction).
struct PyReproduction {
  std::vector<PyGmm> global_models;      // [frame]
  std::vector<PyGaussians> frame_gmr;    // [frame], one Gaussian per input
  PyGaussians product;                   // one Gaussian per input
};

// ---- Shared helpers (bind_common.cpp) ---------------------------------------------------------

// The factor indices of `value` (an int or a sequence of ints) on m, as a bit mask; each must
// exist and appear once. `name` names the argument in errors.
unsigned read_factors(py::handle value, const ManifoldApi& m, const char* name,
                      std::vector<int>* indices = nullptr);

// "0 (R1), 1 (S2)": the factors of m, for messages.
std::string factor_list(const ManifoldApi& m);

// The sub-manifold of m made of the factors of `mask` (DimensionError if it is not supported).
const ManifoldApi& sub_manifold(const ManifoldApi& m, unsigned mask);

// The input and output sub-manifolds of the split of m with the input factors `mask`; a
// DimensionError naming `operation` when they are not both supported, listing the splits that are.
struct Split {
  const ManifoldApi* input;
  const ManifoldApi* output;
};
Split split_of(const ManifoldApi& m, unsigned mask, const char* operation);
std::string supported_splits(const ManifoldApi& m);  // "[0], [1]"

// "points of S2", "tangent vectors of R1 x S2", for array messages.
std::string points_of(const ManifoldApi& m);
std::string tangents_of(const ManifoldApi& m);

// Reads Gauss-Newton options (tolerance, max_iterations, raise_if_not_converged).
GaussNewtonOptions gauss_newton(double tolerance, int max_iterations, bool raise);

// The Python list `value` of riemlab.Gaussian, all on one manifold (DimensionError otherwise);
// `keep` holds them while the GIL is released.
std::vector<const GaussianBase*> read_gaussians(py::handle value, const char* name,
                                                std::vector<GaussianPtr>& keep);

// A Gaussians batch from estimates / GMR answers.
PyGaussians to_batch(const ManifoldApi& m, std::vector<Estimated>&& estimates);
PyGaussians to_batch(const ManifoldApi& m, std::vector<GmrAnswer>&& answers);

// One Python object per result: a Gaussian when the input was a single row, else the batch.
py::object single_or_batch(PyGaussians&& batch, bool single);

void bind_manifolds(py::module_& m);
void bind_gaussians(py::module_& m);
void bind_mixtures(py::module_& m);
void bind_toy(py::module_& m);
void bind_figures(py::module_& m);

}  // namespace riemlab::python
