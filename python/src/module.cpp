// The Python module `riemlab`: the engine and the figures of riemlab with numpy arrays.
// docs/python.md is the guide; each binding file documents its classes.
#include <pybind11/pybind11.h>

#include "engine/manifold/static_manifold.hpp"
#include "python/src/errors.hpp"
#include "python/src/learn_objects.hpp"
#include "python/src/py_objects.hpp"

PYBIND11_MODULE(riemlab, m) {
  m.doc() = R"doc(riemlab: imitation learning on Riemannian manifolds (Zeestraten et al., RA-L 2017) from Python.

Manifolds (any product of R(n), S2, S3: manifold("R1xR3xS3") or R(1) * R(3) * S3) map numpy batches
through the engine's batch kernels (Table I, eqs. 1-5); Gaussian (eq. 6) with mle (7), product (12-15),
condition (16-18) and marginal; GMM (EM), Gmr (19-25), TaskParameters (26-27), TpGmm (Sec. III-D);
read_demonstrations, fit, load_model, Model.reproduce and GMM.save / GMM.load work on a user's own
data and read and write the files of the riemlab program; figure() and render() draw the paper's
figures and scene files headlessly. Errors are
riemlab.Error subclasses (DomainError, CovarianceError, DimensionError, DataError: ValueError;
ConvergenceError: RuntimeError) carrying the engine's messages. See docs/python.md.)doc";
  m.attr("__version__") = "0.1.0";
  m.attr("point_tolerance") = riemlab::kPointTolerance;
  m.attr("cut_locus_tolerance") = riemlab::kCutLocusTolerance;
  m.attr("symmetry_tolerance") = riemlab::kSymmetryTolerance;
  riemlab::python::register_errors(m);
  riemlab::python::bind_manifolds(m);
  riemlab::python::bind_reports(m);
  riemlab::python::bind_gaussian(m);
  riemlab::python::bind_gaussian_batch(m);
  riemlab::python::bind_products(m);
  riemlab::python::bind_gmm(m);
  riemlab::python::bind_gmr(m);
  riemlab::python::bind_task_parameters(m);
  riemlab::python::bind_tpgmm(m);
  riemlab::python::bind_toy(m);
  riemlab::python::bind_tracking(m);
  riemlab::python::bind_demonstrations(m);
  riemlab::python::bind_model_file(m);
  riemlab::python::bind_frames_file(m);
  riemlab::python::bind_fit(m);
  riemlab::python::bind_figures(m);
}
