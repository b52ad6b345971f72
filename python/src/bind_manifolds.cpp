// riemlab.Manifold (a riemlab::Manifold value: any product of R^n, S^2, S^3, paper Sec. II-A, and
// SPD(n), docs/conventions.md) and the maps of Table I over numpy batches (manifold_maps.cpp);
// riemlab.R(d), S2, S3, SPD(n), riemlab.manifold("R1xR3xS3") and the size limits
// (docs/python.md, "Supported manifolds").
#include <pybind11/stl.h>

#include <functional>
#include <string>

#include "engine/errors.hpp"
#include "python/src/manifold_maps.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

PyManifold manifold_named(const std::string& name) {
  return {Manifold::parse(name)};
}

PyManifold euclidean(py::handle d) {
  return {Manifold::euclidean(static_cast<int>(read_integer(d, "R(d): d", 1, kMaxFactorDim)))};
}

PyManifold spd(py::handle n) {
  const int size = static_cast<int>(read_integer(n, "SPD(n): n", 1, kMaxSpdSize));
  std::string name = "SPD";
  name += std::to_string(size);
  return {Manifold::parse(name)};
}

py::tuple factors_of(const Manifold& m) {
  py::tuple out(m.factor_count());
  for (int i = 0; i < m.factor_count(); ++i)
    out[i] = py::cast(PyManifold{m.sub(std::span<const int>(&i, 1))});
  return out;
}

std::string repr_of(const Manifold& m) {
  const std::string& k = m.key();
  if (m.factor_count() == 1 && (k == "S2" || k == "S3")) return "riemlab." + k;
  if (m.factor_count() == 1 && m.factor(0).euclidean()) return "riemlab.R(" + k.substr(1) + ")";
  if (m.factor_count() == 1 && k.starts_with("SPD")) return "riemlab.SPD(" + k.substr(3) + ")";
  return "riemlab.manifold('" + k + "')";
}

constexpr const char* kManifoldDoc =
    R"doc(A manifold of the engine: any product of factors R^n, S^2, S^3 (paper Sec. II-A) and SPD(n).

Get one with riemlab.R(n), riemlab.S2, riemlab.S3, riemlab.SPD(n), riemlab.manifold("R1xR3xS3")
(the paper's notation) or a product R(1) * R(3) * S3; limits: riemlab.max_factors factors,
dimension at most riemlab.max_dim, R^n with n <= riemlab.max_factor_dim, SPD(n) with n <=
riemlab.max_spd_size. Points have `ambient_dim` coordinates (S^2: unit vectors (x, y, z); S^3:
unit quaternions (w, x, y, z), w first; SPD(n): the n*n entries of the matrix, row-major),
tangent vectors `dim` coordinates in the basis of eq. (5) (S^2: R_e^g B2 with e the north pole;
SPD(n): the whitened g^-1/2 U g^-1/2 in the Mandel order, docs/conventions.md). A product's points and
tangent vectors are the concatenations of its factors' ones, in order.

Arrays hold one point or vector per row: (N, width) for a batch, (width,) for one (the result then
has no batch axis); for width 1 also (N,) with N != 1 and a plain number. float32 and integer arrays are
converted to float64; non-contiguous arrays are copied.)doc";

constexpr const char* kExpDoc =
    R"doc(Exp_g(v), eq. (1): the point reached from g along the tangent vector v.

g: one point (the batch kernel of engine/manifold/batch.hpp runs at that base) or one per row of
v. v: tangent vectors at g, (N, dim) or (dim,). threads: 1 (default), k, or 0 for automatic;
results are the same for any number. Returns points, (N, ambient_dim) or (ambient_dim,).
Raises DomainError for a base off the manifold or a non-finite v.)doc";

constexpr const char* kLogDoc =
    R"doc(Log_g(x), eq. (2): the tangent vector at g pointing to x (the inverse of exp).

g: one point or one per row of x. x: points, (N, ambient_dim) or (ambient_dim,). Returns tangent
vectors (N, dim) or (dim,). Raises DomainError for a point off the manifold (norm not 1 within
1e-6 on spheres) and, on S^2, within 1e-12 rad of the antipode of g (the cut locus).)doc";

constexpr const char* kActionDoc =
    R"doc(The action A_g^h(p) (Table I): moves p, given relative to g, to the same place relative to h.

S^2: R_e^h R_e^g^T p; S^3: h * g^-1 * p; R^d: p - g + h. g, h: one point each; p: points.)doc";

constexpr const char* kTransportDoc =
    R"doc(Parallel transport T_g -> T_h along the geodesic, eqs. (3)-(4), as a matrix R in tangent coordinates.

Without v: R, (dim, dim), or (N, dim, dim) for N pairs of rows g, h. With v (tangent vectors at a
single g): the transported vectors R v, (N, dim) or (dim,). Covariances move as R Sigma R^T.)doc";

// name, key, sizes, factors, equality, hashing, printing, pickling.
void bind_manifold_identity(py::class_<PyManifold>& cls) {
  cls.def_property_readonly(
         "name", [](const PyManifold& s) { return s.manifold.name(); },
         "The engine's name, e.g. 'R1 x S2'.")
      .def_property_readonly(
          "key", [](const PyManifold& s) { return s.manifold.key(); },
          "The name riemlab.manifold() takes, e.g. 'R1xS2'.")
      .def_property_readonly(
          "dim", [](const PyManifold& s) { return s.manifold.dim(); },
          "Dimension: coordinates of a tangent vector.")
      .def_property_readonly(
          "ambient_dim", [](const PyManifold& s) { return s.manifold.ambient_dim(); },
          "Coordinates of a point.")
      .def_property_readonly(
          "factors", [](const PyManifold& s) { return factors_of(s.manifold); },
          "The factors of a product, in order (a single factor: itself).")
      .def(
          "__mul__",
          [](const PyManifold& a, const PyManifold& b) {
            return PyManifold{a.manifold * b.manifold};
          },
          "other"_a, "The product manifold: R(1) * S2 is riemlab.manifold('R1xS2').")
      .def("__eq__",
           [](const PyManifold& a, const PyManifold& b) { return a.manifold == b.manifold; })
      .def("__ne__",
           [](const PyManifold& a, const PyManifold& b) { return !(a.manifold == b.manifold); })
      .def("__hash__",
           [](const PyManifold& s) { return std::hash<std::string>()(s.manifold.key()); })
      .def("__repr__", [](const PyManifold& s) { return repr_of(s.manifold); })
      .def("__str__", [](const PyManifold& s) { return s.manifold.key(); })
      .def(py::pickle([](const PyManifold& s) { return py::make_tuple(s.manifold.key()); },
                      [](const py::tuple& state) {
                        if (state.size() != 1)
                          throw py::value_error("riemlab.Manifold: pickled state must be (key,)");
                        return manifold_named(state[0].cast<std::string>());
                      }));
}

// f(manifold, args...) as a method of riemlab.Manifold.
template <class R, class... A>
auto manifold_method(R (*f)(const Manifold&, A...)) {
  return [f](const PyManifold& s, A... args) { return f(s.manifold, args...); };
}

// Table I (manifold_maps.cpp).
void bind_manifold_maps(py::class_<PyManifold>& cls) {
  cls.def_property_readonly(
         "origin", [](const PyManifold& s) { return origin_of(s.manifold); },
         "The origin e at which the tangent bases are defined (eq. 5): 0 on "
         "R^d, the north pole (0, 0, 1) on S^2, (1, 0, 0, 0) on S^3.")
      .def("exp", manifold_method(&map_exp), "g"_a, "v"_a, py::kw_only(), "threads"_a = 1, kExpDoc)
      .def("log", manifold_method(&map_log), "g"_a, "x"_a, py::kw_only(), "threads"_a = 1, kLogDoc)
      .def(
          "exp_e",
          [](const PyManifold& s, py::handle v, py::handle threads) {
            return map_exp(s.manifold, origin_of(s.manifold), v, threads);
          },
          "v"_a, py::kw_only(), "threads"_a = 1, "Exp_e(v) at the origin e (Table I).")
      .def(
          "log_e",
          [](const PyManifold& s, py::handle x, py::handle threads) {
            return map_log(s.manifold, origin_of(s.manifold), x, threads);
          },
          "x"_a, py::kw_only(), "threads"_a = 1, "Log_e(x) at the origin e (Table I).")
      .def("action", manifold_method(&map_action), "g"_a, "h"_a, "p"_a, kActionDoc)
      .def("transport", manifold_method(&map_transport), "g"_a, "h"_a, "v"_a = py::none(), kTransportDoc)
      .def("distance", manifold_method(&map_distance), "g"_a, "x"_a,
           "The geodesic distance |Log_g(x)| (on a product: the root of the sum of the factors' "
           "squared distances). A float for one pair, else (N,).")
      .def("project", manifold_method(&map_project), "x"_a,
           "The nearest points of the manifold (normalisation on spheres; identity on R^d). "
           "Raises DomainError for a vector with no nearest point (zero, non-finite).")
      .def("check", manifold_method(&check_points), "x"_a,
           "Raises DomainError naming the first row of x that is not a point of the manifold "
           "(norm 1 within 1e-6 on spheres, finite everywhere).");
}

}  // namespace

void bind_manifolds(py::module_& m) {
  py::class_<PyManifold> cls(m, "Manifold", kManifoldDoc);
  bind_manifold_identity(cls);
  bind_manifold_maps(cls);
  m.def(
      "manifold", &manifold_named, "name"_a,
      R"doc(The manifold of that name in the paper's notation: "R3", "S2", "R1xR3xS3", "R3 x S3 x R3 x S3", "r1*s2".

Factors R<n> (1 <= n <= 1024), S2, S3, SPD<n> (1 <= n <= 16) joined by 'x' (or '*', U+00D7), at most riemlab.max_factors
of them, dimension at most riemlab.max_dim, at most riemlab.max_name_length characters. Raises
DimensionError (a ValueError) naming the text and what is wrong in it.)doc");
  m.def("R", &euclidean, "d"_a, "Euclidean space R^d, d = 1 ... 1024 (Table I, first column).");
  m.attr("S2") = PyManifold{Manifold::sphere2()};
  m.attr("S3") = PyManifold{Manifold::sphere3()};
  m.def("SPD", &spd, "n"_a,
        "The n x n symmetric positive definite matrices with the affine-invariant metric, "
        "n = 1 ... 16 (docs/conventions.md, \"SPD(n)\"); a factor of any product: "
        "riemlab.R(1) * riemlab.SPD(2).");
  m.attr("max_factors") = kMaxFactors;
  m.attr("max_dim") = kMaxDim;
  m.attr("max_factor_dim") = kMaxFactorDim;
  m.attr("max_spd_size") = kMaxSpdSize;
  m.attr("max_name_length") = kMaxNameLength;
  m.attr("factor_kinds") = factor_kinds_help();
}

}  // namespace riemlab::python
