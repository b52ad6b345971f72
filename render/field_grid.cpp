#include "render/field_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>

#include "engine/errors.hpp"
#include "engine/gaussian/batch.hpp"
#include "engine/parallel/thread_pool.hpp"

namespace riemlab::render {
namespace {

using Point = Eigen::Vector3d;

// Texels per task of the bake: the engine's batch task size, so a task stays in the L1/L2 cache.
constexpr std::size_t kTaskTexels = 4096;

// One term of the field in double precision, promoted from the scene's floats.
struct Term {
  Eigen::Matrix3d rotation;
  Eigen::Matrix2d precision;
  double constant;
};

std::vector<Term> promoted_terms(const SphereField& field) {
  std::vector<Term> terms;
  for (const FieldTerm& t : field.terms) {
    terms.push_back({t.rotation.cast<double>(), t.precision.cast<double>(),
                     static_cast<double>(t.constant)});
  }
  return terms;
}

// constant - 1/2 u^T P u, u = Log_e(R^T x); along the first tangent axis at the antipode.
double term_value(const Term& t, const Point& x) {
  const Point y = t.rotation.transpose() * x;
  const double s = std::hypot(y.x(), y.y());
  const double angle = std::atan2(s, y.z());
  const Eigen::Vector2d dir = s > 0.0 ? Eigen::Vector2d(y.x() / s, y.y() / s)
                                      : Eigen::Vector2d(1.0, 0.0);
  return t.constant - 0.5 * angle * angle * dir.dot(t.precision * dir);
}

// The unit directions of every atlas texel's centre (aprons included; the atlas's unused texels,
// none with this layout), row by row; made once per face size.
std::shared_ptr<const std::vector<Point>> texel_directions(int n) {
  static std::mutex mutex;
  static std::map<int, std::shared_ptr<const std::vector<Point>>> made;
  const std::lock_guard lock(mutex);
  auto& slot = made[n];
  if (!slot) {
    const int block = n + 2, width = 3 * block, height = 2 * block;
    auto directions = std::make_shared<std::vector<Point>>();
    directions->reserve(static_cast<std::size_t>(width) * height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const int face = (y / block) * 3 + x / block;
        const int i = x % block - 1, j = y % block - 1;  // -1 .. N
        directions->push_back(cube_direction(face, (i + 0.5) / n, (j + 0.5) / n));
      }
    }
    slot = std::move(directions);
  }
  return slot;
}

// The cell of texel centres around face coordinates (s, t) in [0, 1]: its lower-left texel
// (i0, j0) in [-1, N - 1] and the position inside it.
struct Cell {
  int i0, j0;
  double fu, fv;
};
Cell cell_of(double s, double t, int n) {
  const double u = s * n - 0.5, v = t * n - 0.5;  // in [-1/2, N - 1/2]
  const int i0 = std::clamp(static_cast<int>(std::floor(u)), -1, n - 1);
  const int j0 = std::clamp(static_cast<int>(std::floor(v)), -1, n - 1);
  return {i0, j0, std::clamp(u - i0, 0.0, 1.0), std::clamp(v - j0, 0.0, 1.0)};
}

}  // namespace

CubeCoordinate cube_coordinate(const Eigen::Vector3d& r) {
  const double ax = std::abs(r.x()), ay = std::abs(r.y()), az = std::abs(r.z());
  int face;
  double ma, sc, tc;
  if (ax >= ay && ax >= az) {
    face = r.x() > 0.0 ? 0 : 1;
    ma = ax;
    sc = r.x() > 0.0 ? -r.z() : r.z();
    tc = -r.y();
  } else if (ay >= az) {
    face = r.y() > 0.0 ? 2 : 3;
    ma = ay;
    sc = r.x();
    tc = r.y() > 0.0 ? r.z() : -r.z();
  } else {
    face = r.z() > 0.0 ? 4 : 5;
    ma = az;
    sc = r.z() > 0.0 ? r.x() : -r.x();
    tc = -r.y();
  }
  return {face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)};
}

Eigen::Vector3d cube_direction(int face, double s, double t) {
  const double sc = 2.0 * s - 1.0, tc = 2.0 * t - 1.0;
  Point r;
  switch (face) {
    case 0: r = Point(1.0, -tc, -sc); break;
    case 1: r = Point(-1.0, -tc, sc); break;
    case 2: r = Point(sc, 1.0, tc); break;
    case 3: r = Point(sc, -1.0, -tc); break;
    case 4: r = Point(sc, -tc, 1.0); break;
    case 5: r = Point(-sc, -tc, -1.0); break;
    default: throw std::invalid_argument("cube_direction: no face " + std::to_string(face));
  }
  return r.normalized();  // also for (s, t) a little outside [0, 1]: the aprons
}

double FieldGrid::bilinear(const Eigen::Vector3d& direction) const {
  const CubeCoordinate c = cube_coordinate(direction);
  const Cell cell = cell_of(c.s, c.t, face_size);
  const auto f = [&](int di, int dj) {
    return static_cast<double>(at(c.face, cell.i0 + di, cell.j0 + dj));
  };
  const double bottom = (1.0 - cell.fu) * f(0, 0) + cell.fu * f(1, 0);
  const double top = (1.0 - cell.fu) * f(0, 1) + cell.fu * f(1, 1);
  return (1.0 - cell.fv) * bottom + cell.fv * top;
}

double FieldGrid::interpolation_bound(const Eigen::Vector3d& direction) const {
  const CubeCoordinate c = cube_coordinate(direction);
  const Cell cell = cell_of(c.s, c.t, face_size);
  const int n = face_size;
  double dss = 0.0, dtt = 0.0;  // largest |second difference| = h^2 |f_ss|, h^2 |f_tt|
  for (int j = cell.j0 - 1; j <= cell.j0 + 2; ++j) {
    for (int i = cell.i0 - 1; i <= cell.i0 + 2; ++i) {
      const int ic = std::clamp(i, 0, n - 1), jc = std::clamp(j, 0, n - 1);
      const double centre = at(c.face, ic, jc);
      dss = std::max(dss, std::abs(double(at(c.face, ic + 1, jc)) - 2.0 * centre +
                                   double(at(c.face, ic - 1, jc))));
      dtt = std::max(dtt, std::abs(double(at(c.face, ic, jc + 1)) - 2.0 * centre +
                                   double(at(c.face, ic, jc - 1))));
    }
  }
  return 2.0 * (dss + dtt) / 8.0;
}

double field_value(const SphereField& field, const Eigen::Vector3d& x) {
  const std::vector<Term> terms = promoted_terms(field);
  if (field.combine == FieldCombine::sum) {
    double sum = 0.0;
    for (const Term& t : terms) sum += term_value(t, x);
    return sum;
  }
  double top = -std::numeric_limits<double>::infinity();
  std::vector<double> values;
  for (const Term& t : terms) {
    values.push_back(term_value(t, x));
    top = std::max(top, values.back());
  }
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (double v : values) sum += std::exp(v - top);
  return top + std::log(sum);
}

FieldGrid bake_field(const SphereField& field, int face_size, int threads) {
  if (face_size < 2)
    throw std::invalid_argument("bake_field: a face needs at least 2 x 2 texels, got " +
                                std::to_string(face_size));
  if (field.terms.size() > static_cast<std::size_t>(kMaxFieldTerms))
    throw std::invalid_argument("bake_field: at most " + std::to_string(kMaxFieldTerms) +
                                " field terms, got " + std::to_string(field.terms.size()));
  const std::shared_ptr<const std::vector<Point>> directions = texel_directions(face_size);
  const std::vector<Term> terms = promoted_terms(field);
  const bool log_sum_exp = field.combine == FieldCombine::log_sum_exp;
  FieldGrid grid;
  grid.face_size = face_size;
  grid.width = 3 * (face_size + 2);
  grid.height = 2 * (face_size + 2);
  grid.values.assign(directions->size(), 0.0f);
  if (terms.empty()) return grid;

  const std::size_t total = directions->size();
  const std::size_t tasks = (total + kTaskTexels - 1) / kTaskTexels;
  const int workers = threads > 0 ? threads
                                  : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  parallel::for_tasks(tasks, workers, [&](std::size_t task) {
    const std::size_t begin = task * kTaskTexels, end = std::min(total, begin + kTaskTexels);
    const std::size_t n = end - begin;
    const std::span<const Point> points(directions->data() + begin, n);
    // term_k at each texel: [k][texel]
    std::vector<double> values(terms.size() * n);
    for (std::size_t k = 0; k < terms.size(); ++k) {
      const Term& t = terms[k];
      const std::span<double> out(values.data() + k * n, n);
      try {
        // eq. (6)'s exponent with the term's constant: constant - 1/2 Log^T P Log, one thread here
        // (the tasks are what is spread over the threads).
        s2_quadratic_form_many(t.rotation, t.precision, t.constant, -0.5, points, out);
      } catch (const DomainError&) {
        // A texel centre at the antipode of this term's mean (the cut locus): no logarithm there.
        for (std::size_t i = 0; i < n; ++i) out[i] = term_value(t, points[i]);
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      double v;
      if (!log_sum_exp) {
        v = 0.0;
        for (std::size_t k = 0; k < terms.size(); ++k) v += values[k * n + i];
      } else {
        double top = -std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < terms.size(); ++k) top = std::max(top, values[k * n + i]);
        double sum = 0.0;
        for (std::size_t k = 0; k < terms.size(); ++k) sum += std::exp(values[k * n + i] - top);
        v = top + std::log(sum);
      }
      grid.values[begin + i] = static_cast<float>(v);
    }
  });
  return grid;
}

}  // namespace riemlab::render
