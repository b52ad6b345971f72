// riemlab.Manifold and the maps of Table I over numpy batches; riemlab.R(d), S2, S3,
// riemlab.manifold("R1xS2"), riemlab.manifolds().
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "python/src/py_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

std::string available() {
  std::string out;
  for (const ManifoldApi* m : all_manifolds()) out += (out.empty() ? "" : ", ") + m->key();
  return out;
}

// "R1 x S2", "r1xs2", "R1*S2", "R^1 x S^2" -> "R1xS2".
std::string normalised_key(const std::string& text) {
  std::string upper;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = text[i];
    if (c == 0xC3 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x97) {
      upper += 'X';  // the multiplication sign, U+00D7
      ++i;
    } else if (c == '*') {
      upper += 'X';
    } else if (c != ' ' && c != '\t' && c != '^') {
      upper += static_cast<char>(std::toupper(c));
    }
  }
  std::string key;
  for (char c : upper) key += c == 'X' ? 'x' : c;
  return key;
}

const ManifoldApi& lookup(const std::string& key, const std::string& asked) {
  if (const ManifoldApi* m = find_manifold(key)) return *m;
  throw py::value_error("no manifold " + asked + " in riemlab (available: " + available() +
                        "; see riemlab.manifolds())");
}

PyManifold manifold_named(const std::string& name) {
  return manifold_object(lookup(normalised_key(name), "'" + name + "'"));
}

PyManifold euclidean(py::handle d) {
  const std::int64_t n = read_integer(d, "R(d): d", 1, 1000);
  if (n > 6)
    throw py::value_error("R(d): d = " + std::to_string(n) + " is not available; R(1) to R(6) "
                          "are (products of them with S2 and S3: riemlab.manifolds())");
  return manifold_object(lookup("R" + std::to_string(n), "R" + std::to_string(n)));
}

int read_threads(py::handle threads) {
  return static_cast<int>(read_integer(threads, "threads", 0, 256));
}

void same_rows(const RowsArg& a, const RowsArg& b, const char* na, const char* nb) {
  if (a.rows.rows != b.rows.rows)
    throw DimensionError(std::string(na) + " has " + std::to_string(a.rows.rows) + " rows but " +
                         nb + " has " + std::to_string(b.rows.rows) +
                         " (give one base point, or one per row)");
}

py::array_t<double> map_exp(const PyManifold& self, py::handle g, py::handle v, py::handle threads) {
  const ManifoldApi& m = self.get();
  const RowsArg base = read_rows(g, "g", m.ambient_dim(), points_of(m));
  const RowsArg tangent = read_rows(v, "v", m.dim(), tangents_of(m));
  const int t = read_threads(threads);
  if (!base.single) same_rows(base, tangent, "g", "v");
  py::array_t<double> out =
      new_rows(tangent.rows.rows, m.ambient_dim(), tangent.single && base.single, "exp");
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    if (base.single) m.exp(base.data(), tangent.rows, o, t);
    else m.exp_pairs(base.rows, tangent.rows, o);
  }
  return out;
}

py::array_t<double> map_log(const PyManifold& self, py::handle g, py::handle x, py::handle threads) {
  const ManifoldApi& m = self.get();
  const RowsArg base = read_rows(g, "g", m.ambient_dim(), points_of(m));
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  const int t = read_threads(threads);
  if (!base.single) same_rows(base, points, "g", "x");
  py::array_t<double> out = new_rows(points.rows.rows, m.dim(), points.single && base.single, "log");
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    if (base.single) m.log(base.data(), points.rows, o, t);
    else m.log_pairs(base.rows, points.rows, o);
  }
  return out;
}

py::array_t<double> origin_of(const ManifoldApi& m) {
  py::array_t<double> out = new_rows(1, m.ambient_dim(), true, "origin");
  m.origin(data_of(out));
  return out;
}

py::array_t<double> map_action(const PyManifold& self, py::handle g, py::handle h, py::handle p) {
  const ManifoldApi& m = self.get();
  const RowsArg from = read_row(g, "g", m.ambient_dim(), "a point of " + m.key());
  const RowsArg to = read_row(h, "h", m.ambient_dim(), "a point of " + m.key());
  const RowsArg points = read_rows(p, "p", m.ambient_dim(), points_of(m));
  py::array_t<double> out = new_rows(points.rows.rows, m.ambient_dim(), points.single, "action");
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    m.action(from.data(), to.data(), points.rows, o);
  }
  return out;
}

py::array_t<double> map_transport(const PyManifold& self, py::handle g, py::handle h, py::handle v) {
  const ManifoldApi& m = self.get();
  const RowsArg from = read_rows(g, "g", m.ambient_dim(), points_of(m));
  const RowsArg to = read_rows(h, "h", m.ambient_dim(), points_of(m));
  if (from.single != to.single || (!from.single && from.rows.rows != to.rows.rows))
    throw DimensionError("transport: g and h must both be one point or have the same number of "
                         "rows (got " + std::to_string(from.rows.rows) + " and " +
                         std::to_string(to.rows.rows) + ")");
  if (!v.is_none()) {
    if (!from.single)
      throw DimensionError("transport: v needs a single pair of points g, h");
    const RowsArg vectors = read_rows(v, "v", m.dim(), tangents_of(m) + " at g");
    py::array_t<double> out = new_rows(vectors.rows.rows, m.dim(), vectors.single, "transport");
    double* o = data_of(out);
    {
      py::gil_scoped_release release;
      m.transport_vectors(from.data(), to.data(), vectors.rows, o);
    }
    return out;
  }
  py::array_t<double> out = new_matrices(from.rows.rows, m.dim(), from.single);
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    if (from.single) m.transport(from.data(), to.data(), o);
    else m.transport_pairs(from.rows, to.rows, o);
  }
  return out;
}

py::object map_distance(const PyManifold& self, py::handle g, py::handle x) {
  const ManifoldApi& m = self.get();
  const RowsArg base = read_rows(g, "g", m.ambient_dim(), points_of(m));
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  if (!base.single) same_rows(base, points, "g", "x");
  py::array_t<double> out = new_vector(points.rows.rows);
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    if (base.single) m.distance(base.data(), points.rows, o);
    else m.distance_pairs(base.rows, points.rows, o);
  }
  if (base.single && points.single) return py::float_(o[0]);
  return out;
}

py::array_t<double> map_project(const PyManifold& self, py::handle x) {
  const ManifoldApi& m = self.get();
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), "vectors in the ambient space of " + m.key());
  py::array_t<double> out = new_rows(points.rows.rows, m.ambient_dim(), points.single, "project");
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    m.project(points.rows, o);
  }
  return out;
}

// The product of two manifolds, supported or not yet (a step of R(3) * S3 * S2 * R(1)).
PyManifold product_of(const PyManifold& a, const PyManifold& b) {
  const std::string key = a.name() + "x" + b.name();
  if (const ManifoldApi* m = find_manifold(key)) return manifold_object(*m);
  return PyManifold{nullptr, key};
}

std::string repr_of(const ManifoldApi& m) {
  const std::string& k = m.key();
  if (k == "S2" || k == "S3") return "riemlab." + k;
  if (m.factors().size() == 1 && k[0] == 'R') return "riemlab.R(" + k.substr(1) + ")";
  return "riemlab.manifold('" + k + "')";
}

constexpr const char* kManifoldDoc = R"doc(A manifold of the engine: R^d (d <= 6), S^2, S^3 or a product of them (paper Sec. II).

Get one with riemlab.R(d), riemlab.S2, riemlab.S3, riemlab.manifold("R1xS2") or a product
R(1) * S2; riemlab.manifolds() lists all. Points have `ambient_dim` coordinates (S^2: unit vectors
(x, y, z); S^3: unit quaternions (w, x, y, z), w first), tangent vectors `dim` coordinates in the
basis of eq. (5) (S^2: R_e^g B2 with e the north pole). A product's points and tangent vectors are
the concatenations of its factors' ones, in order.

Arrays hold one point or vector per row: (N, width) for a batch, (width,) for one (the result then
has no batch axis); for width 1 also (N,) with N != 1 and a plain number. float32 and integer arrays are
converted to float64; non-contiguous arrays are copied.)doc";

}  // namespace

const ManifoldApi& PyManifold::get() const {
  if (api) return *api;
  return lookup(key, key);
}

void bind_manifolds(py::module_& m) {
  py::class_<PyManifold> cls(m, "Manifold", kManifoldDoc);
  cls.def_property_readonly("name", [](const PyManifold& s) { return s.get().name(); },
                            "The engine's name, e.g. 'R1 x S2'.")
      .def_property_readonly("key", [](const PyManifold& s) { return s.get().key(); },
                             "The name riemlab.manifold() takes, e.g. 'R1xS2'.")
      .def_property_readonly("dim", [](const PyManifold& s) { return s.get().dim(); },
                             "Dimension: coordinates of a tangent vector.")
      .def_property_readonly("ambient_dim", [](const PyManifold& s) { return s.get().ambient_dim(); },
                             "Coordinates of a point.")
      .def_property_readonly(
          "factors",
          [](const PyManifold& s) {
            py::list out;
            for (const ManifoldApi* f : s.get().factors()) out.append(manifold_object(*f));
            return py::tuple(out);
          },
          "The factors of a product, in order (a manifold that is not a product: itself).")
      .def_property_readonly("origin", [](const PyManifold& s) { return origin_of(s.get()); },
                             "The origin e at which the tangent bases are defined (eq. 5): 0 on "
                             "R^d, the north pole (0, 0, 1) on S^2, (1, 0, 0, 0) on S^3.")
      .def("exp", &map_exp, "g"_a, "v"_a, py::kw_only(), "threads"_a = 1,
           R"doc(Exp_g(v), eq. (1): the point reached from g along the tangent vector v.

g: one point (the batch kernel of engine/manifold/batch.hpp runs at that base) or one per row of
v. v: tangent vectors at g, (N, dim) or (dim,). threads: 1 (default), k, or 0 for automatic;
results are the same for any number. Returns points, (N, ambient_dim) or (ambient_dim,).
Raises DomainError for a base off the manifold or a non-finite v.)doc")
      .def("log", &map_log, "g"_a, "x"_a, py::kw_only(), "threads"_a = 1,
           R"doc(Log_g(x), eq. (2): the tangent vector at g pointing to x (the inverse of exp).

g: one point or one per row of x. x: points, (N, ambient_dim) or (ambient_dim,). Returns tangent
vectors (N, dim) or (dim,). Raises DomainError for a point off the manifold (norm not 1 within
1e-6 on spheres) and, on S^2, within 1e-12 rad of the antipode of g (the cut locus).)doc")
      .def(
          "exp_e",
          [](const PyManifold& s, py::handle v, py::handle threads) {
            return map_exp(s, origin_of(s.get()), v, threads);
          },
          "v"_a, py::kw_only(), "threads"_a = 1, "Exp_e(v) at the origin e (Table I).")
      .def(
          "log_e",
          [](const PyManifold& s, py::handle x, py::handle threads) {
            return map_log(s, origin_of(s.get()), x, threads);
          },
          "x"_a, py::kw_only(), "threads"_a = 1, "Log_e(x) at the origin e (Table I).")
      .def("action", &map_action, "g"_a, "h"_a, "p"_a,
           R"doc(The action A_g^h(p) (Table I): moves p, given relative to g, to the same place relative to h.

S^2: R_e^h R_e^g^T p; S^3: h * g^-1 * p; R^d: p - g + h. g, h: one point each; p: points.)doc")
      .def("transport", &map_transport, "g"_a, "h"_a, "v"_a = py::none(),
           R"doc(Parallel transport T_g -> T_h along the geodesic, eqs. (3)-(4), as a matrix R in tangent coordinates.

Without v: R, (dim, dim), or (N, dim, dim) for N pairs of rows g, h. With v (tangent vectors at a
single g): the transported vectors R v, (N, dim) or (dim,). Covariances move as R Sigma R^T.)doc")
      .def("distance", &map_distance, "g"_a, "x"_a,
           "The geodesic distance |Log_g(x)| (on a product: the root of the sum of the factors' "
           "squared distances). A float for one pair, else (N,).")
      .def("project", &map_project, "x"_a,
           "The nearest points of the manifold (normalisation on spheres; identity on R^d). "
           "Raises DomainError for a vector with no nearest point (zero, non-finite).")
      .def(
          "check",
          [](const PyManifold& s, py::handle x) {
            const RowsArg points = read_rows(x, "x", s.get().ambient_dim(), points_of(s.get()));
            s.get().check_points(points.rows, "point");
          },
          "x"_a,
          "Raises DomainError naming the first row of x that is not a point of the manifold "
          "(norm 1 within 1e-6 on spheres, finite everywhere).")
      .def("__mul__", &product_of, "other"_a,
           "The product manifold: R(1) * S2 is riemlab.manifold('R1xS2').")
      .def("__eq__", [](const PyManifold& a, const PyManifold& b) { return a.name() == b.name(); })
      .def("__ne__", [](const PyManifold& a, const PyManifold& b) { return a.name() != b.name(); })
      .def("__hash__", [](const PyManifold& s) { return std::hash<std::string>()(s.name()); })
      .def("__repr__",
           [](const PyManifold& s) {
             return s.api ? repr_of(*s.api) : "riemlab.manifold('" + s.key + "') (not supported)";
           })
      .def("__str__", [](const PyManifold& s) { return s.name(); })
      // Pickled by its key (a supported manifold only: get() raises the listing error otherwise).
      .def(py::pickle([](const PyManifold& s) { return py::make_tuple(s.get().key()); },
                      [](const py::tuple& state) {
                        if (state.size() != 1)
                          throw py::value_error("riemlab.Manifold: pickled state must be (key,)");
                        return manifold_named(state[0].cast<std::string>());
                      }));

  m.def("manifold", &manifold_named, "name"_a,
        R"doc(The manifold of that name: "R3", "S2", "S3", or a product as the paper writes it, "R1xS2", "R3 x S3 x R3 x S3".

Raises ValueError listing the available manifolds for any other name.)doc");
  m.def("R", &euclidean, "d"_a, "Euclidean space R^d, d = 1 ... 6 (Table I, first column).");
  m.def(
      "manifolds",
      [] {
        std::vector<std::string> out;
        for (const ManifoldApi* a : all_manifolds()) out.push_back(a->key());
        return out;
      },
      "The names of every manifold the module supports, in the order of python/CMakeLists.txt.");
  m.attr("S2") = manifold_object(lookup("S2", "S2"));
  m.attr("S3") = manifold_object(lookup("S3", "S3"));
}

}  // namespace riemlab::python
