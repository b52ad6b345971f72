// A triangle mesh of the unit sphere. CGAL-free interface; the mesh itself is made by CGAL in
// sphere_mesh_cgal.cpp (its own static library, so CGAL's compile cost and flags stay there).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace riemlab::render {

struct SphereMesh {
  std::vector<Eigen::Vector3f> positions;              // unit vectors; also the normals
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

// Icosahedron refined by `levels` steps of Loop subdivision, every vertex re-projected onto the
// unit sphere after each step: 20 * 4^levels triangles (levels = 4 gives 5,120, 5 gives 20,480).
// Deterministic: the same levels always give the same arrays. Throws std::invalid_argument for
// levels outside [0, 7].
SphereMesh make_sphere_mesh(int levels);

// The same mesh, computed once per level and kept for the life of the process (thread-safe).
const SphereMesh& cached_sphere_mesh(int levels);

}  // namespace riemlab::render
