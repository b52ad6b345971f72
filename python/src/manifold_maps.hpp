// The maps of Table I over numpy batches, for riemlab.Manifold (bind_manifolds.cpp): each reads
// its arguments (arrays.hpp), releases the GIL and calls the engine's run-time Manifold
// (engine/manifold/manifold.hpp) or its batch kernels (engine/manifold/batch.hpp).
#pragma once

#include "python/src/py_objects.hpp"

namespace riemlab::python {

// Exp_g(v), eq. (1); Log_g(x), eq. (2). g one point (the batch kernels) or one per row.
py::array_t<double> map_exp(const Manifold& m, py::handle g, py::handle v, py::handle threads);
py::array_t<double> map_log(const Manifold& m, py::handle g, py::handle x, py::handle threads);

// The action A_g^h(p) (Table I) of every row p.
py::array_t<double> map_action(const Manifold& m, py::handle g, py::handle h, py::handle p);

// Parallel transport, eqs. (3)-(4): the matrix (one pair or one per row), or with v the vectors.
py::array_t<double> map_transport(const Manifold& m, py::handle g, py::handle h, py::handle v);

// |Log_g(x)| (a float for one pair); the nearest points; DomainError for a row off m.
py::object map_distance(const Manifold& m, py::handle g, py::handle x);
py::array_t<double> map_project(const Manifold& m, py::handle x);
void check_points(const Manifold& m, py::handle x);

py::array_t<double> origin_of(const Manifold& m);

}  // namespace riemlab::python
