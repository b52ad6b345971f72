// Table I over numpy batches (manifold_maps.hpp).
#include "python/src/manifold_maps.hpp"

#include <string>

#include "engine/errors.hpp"
#include "engine/manifold/batch.hpp"
#include "python/src/row_errors.hpp"

namespace riemlab::python {
namespace {

void same_rows(const RowsArg& a, const RowsArg& b, const char* na, const char* nb) {
  if (a.n != b.n)
    throw DimensionError(std::string(na) + " has " + std::to_string(a.n) + " rows but " + nb +
                         " has " + std::to_string(b.n) + " (give one base point, or one per row)");
}

// f(i) for every row i, its engine errors naming the row.
template <class F>
void each_row(Eigen::Index n, const char* operation, const char* noun, F&& f) {
  for (Eigen::Index i = 0; i < n; ++i)
    indexed(operation, noun, static_cast<std::size_t>(i), [&] { f(i); });
}

}  // namespace

py::array_t<double> origin_of(const Manifold& m) {
  return vector_array(m.origin(), "origin");
}

py::array_t<double> map_exp(const Manifold& m, py::handle g, py::handle v, py::handle threads) {
  const RowsArg base = read_rows(g, "g", m.ambient_dim(), points_of(m));
  const RowsArg tangent = read_rows(v, "v", m.dim(), tangents_of(m));
  const int t = read_threads(threads);
  if (!base.single) same_rows(base, tangent, "g", "v");
  py::array_t<double> out =
      new_rows(tangent.n, m.ambient_dim(), tangent.single && base.single, "exp");
  auto y = columns_of(out, m.ambient_dim(), tangent.n);
  py::gil_scoped_release release;
  const auto b = base.columns(), x = tangent.columns();
  if (base.single) {
    exp_many(m, base.vector(), x, y, BatchOptions{t});
  } else {
    each_row(x.cols(), "exp", "row", [&](Eigen::Index i) { m.exp(b.col(i), x.col(i), y.col(i)); });
  }
  return out;
}

py::array_t<double> map_log(const Manifold& m, py::handle g, py::handle x, py::handle threads) {
  const RowsArg base = read_rows(g, "g", m.ambient_dim(), points_of(m));
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  const int t = read_threads(threads);
  if (!base.single) same_rows(base, points, "g", "x");
  py::array_t<double> out = new_rows(points.n, m.dim(), points.single && base.single, "log");
  auto v = columns_of(out, m.dim(), points.n);
  py::gil_scoped_release release;
  const auto b = base.columns(), p = points.columns();
  if (base.single) {
    log_many(m, base.vector(), p, v, BatchOptions{t});
  } else {
    each_row(p.cols(), "log", "row", [&](Eigen::Index i) { m.log(b.col(i), p.col(i), v.col(i)); });
  }
  return out;
}

// The factors' actions check p only on spheres; here g, h and every p are checked on every
// manifold.
py::array_t<double> map_action(const Manifold& m, py::handle g, py::handle h, py::handle p) {
  const RowsArg from = read_row(g, "g", m.ambient_dim(), a_point_of(m));
  const RowsArg to = read_row(h, "h", m.ambient_dim(), a_point_of(m));
  const RowsArg points = read_rows(p, "p", m.ambient_dim(), points_of(m));
  py::array_t<double> out = new_rows(points.n, m.ambient_dim(), points.single, "action");
  auto y = columns_of(out, m.ambient_dim(), points.n);
  py::gil_scoped_release release;
  m.check_point(from.vector(), "action: g");
  m.check_point(to.vector(), "action: h");
  const auto x = points.columns();
  each_row(x.cols(), "action", "point", [&](Eigen::Index i) {
    m.check_point(x.col(i), "action: point p");
    m.action(from.vector(), to.vector(), x.col(i), y.col(i));
  });
  return out;
}

namespace {

// R v for every row v, R = transport(g, h) (eqs. 3-4).
py::array_t<double> transport_vectors(const Manifold& m, const RowsArg& from, const RowsArg& to,
                                      py::handle v) {
  if (!from.single) throw DimensionError("transport: v needs a single pair of points g, h");
  const RowsArg vectors = read_rows(v, "v", m.dim(), tangents_of(m) + " at g");
  py::array_t<double> out = new_rows(vectors.n, m.dim(), vectors.single, "transport");
  auto y = columns_of(out, m.dim(), vectors.n);
  py::gil_scoped_release release;
  const Eigen::MatrixXd r = m.transport(from.vector(), to.vector());
  const auto x = vectors.columns();
  for (Eigen::Index i = 0; i < x.cols(); ++i) y.col(i).noalias() = r * x.col(i);
  return out;
}

}  // namespace

py::array_t<double> map_transport(const Manifold& m, py::handle g, py::handle h, py::handle v) {
  const RowsArg from = read_rows(g, "g", m.ambient_dim(), points_of(m));
  const RowsArg to = read_rows(h, "h", m.ambient_dim(), points_of(m));
  if (from.single != to.single || (!from.single && from.n != to.n))
    throw DimensionError("transport: g and h must both be one point or have the same number of "
                         "rows (got " + std::to_string(from.n) + " and " + std::to_string(to.n) +
                         ")");
  if (!v.is_none()) return transport_vectors(m, from, to, v);
  const int d = m.dim();
  py::array_t<double> out = new_matrices(from.n, d, from.single);
  double* o = data_of(out);
  py::gil_scoped_release release;
  const auto a = from.columns(), b = to.columns();
  each_row(a.cols(), "transport", "row",
           [&](Eigen::Index i) { put_matrix(m.transport(a.col(i), b.col(i)), o + i * d * d); });
  return out;
}

// The factors' distances do not check their arguments; here they are.
py::object map_distance(const Manifold& m, py::handle g, py::handle x) {
  const RowsArg base = read_rows(g, "g", m.ambient_dim(), points_of(m));
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  if (!base.single) same_rows(base, points, "g", "x");
  py::array_t<double> out = new_vector(points.n);
  double* o = data_of(out);
  {
    py::gil_scoped_release release;
    const auto b = base.columns(), p = points.columns();
    if (base.single) m.check_point(base.vector(), "distance: g");
    const char* noun = base.single ? "point" : "row";
    each_row(p.cols(), "distance", noun, [&](Eigen::Index i) {
      const auto from = b.col(base.single ? 0 : i);
      if (!base.single) m.check_point(from, "distance: point g");
      m.check_point(p.col(i), "distance: point x");
      o[i] = m.distance(from, p.col(i));
    });
  }
  if (base.single && points.single) return py::float_(o[0]);
  return out;
}

py::array_t<double> map_project(const Manifold& m, py::handle x) {
  const RowsArg points =
      read_rows(x, "x", m.ambient_dim(), "vectors in the ambient space of " + m.key());
  py::array_t<double> out = new_rows(points.n, m.ambient_dim(), points.single, "project");
  auto y = columns_of(out, m.ambient_dim(), points.n);
  py::gil_scoped_release release;
  const auto p = points.columns();
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    m.project(p.col(i), y.col(i));
    try {
      m.check_point(y.col(i), "project");
    } catch (const DomainError&) {
      throw DomainError("project: point " + std::to_string(i) + ": " + format(p.col(i)) +
                        " has no nearest point on " + m.name());
    }
  }
  return out;
}

void check_points(const Manifold& m, py::handle x) {
  const RowsArg points = read_rows(x, "x", m.ambient_dim(), points_of(m));
  const auto p = points.columns();
  for (Eigen::Index i = 0; i < p.cols(); ++i) m.check_point(p.col(i), "point " + std::to_string(i));
}

}  // namespace riemlab::python
