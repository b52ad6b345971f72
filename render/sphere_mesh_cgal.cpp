// Sphere meshes from CGAL: icosahedron + Loop subdivision (CGAL::Subdivision_method_3), each level
// re-projected onto the unit sphere. The only translation unit of the project that sees CGAL.
#include "render/sphere_mesh.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>

namespace riemlab::render {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

Point on_unit_sphere(const Point& p) {
  const double n = std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
  return {p.x() / n, p.y() / n, p.z() / n};
}

// The regular icosahedron: 12 vertices (0, +-1, +-phi) and cyclic permutations, 20 faces wound
// counter-clockwise seen from outside.
Mesh icosahedron() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  const double c[12][3] = {{-1, phi, 0}, {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0},
                           {0, -1, phi}, {0, 1, phi},  {0, -1, -phi}, {0, 1, -phi},
                           {phi, 0, -1}, {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                        {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                        {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                        {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for (const auto& p : c) v.push_back(mesh.add_vertex(on_unit_sphere(Point(p[0], p[1], p[2]))));
  for (const auto& t : f) mesh.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return mesh;
}

}  // namespace

SphereMesh make_sphere_mesh(int levels) {
  if (levels < 0 || levels > 7) {
    throw std::invalid_argument("make_sphere_mesh: levels must be in [0, 7], got " +
                                std::to_string(levels));
  }
  Mesh mesh = icosahedron();
  for (int i = 0; i < levels; ++i) {
    CGAL::Subdivision_method_3::Loop_subdivision(
        mesh, CGAL::parameters::number_of_iterations(1));
    for (const auto v : mesh.vertices()) mesh.point(v) = on_unit_sphere(mesh.point(v));
  }
  SphereMesh out;
  out.positions.reserve(mesh.number_of_vertices());
  std::map<Mesh::Vertex_index, std::uint32_t> index;  // Surface_mesh indices may have gaps
  for (const auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    index[v] = static_cast<std::uint32_t>(out.positions.size());
    out.positions.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                               static_cast<float>(p.z()));
  }
  out.triangles.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> tri{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) tri[k++] = index[v];
    out.triangles.push_back(tri);
  }
  return out;
}

const SphereMesh& cached_sphere_mesh(int levels) {
  static std::mutex mutex;
  static std::map<int, SphereMesh> cache;
  const std::lock_guard lock(mutex);
  auto it = cache.find(levels);
  if (it == cache.end()) it = cache.emplace(levels, make_sphere_mesh(levels)).first;
  return it->second;
}

}  // namespace riemlab::render
