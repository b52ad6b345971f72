// The heatmap's field (scene.hpp's SphereField) baked once per field into a cube map of float
// values: sphere.frag then only looks the value up (bilinear interpolation of values, never of
// colours) and colours it, so the colour map, range and contours stay per pixel while orbiting
// costs a texture fetch instead of every Gaussian's logarithm at every pixel.
//
// Faces: those of GL's cube map (GL 3.3 core, section 8.13), +X, -X, +Y, -Y, +Z, -Z. A direction r
// maps to the face of its largest coordinate ma and to
//   +X: (sc, tc) = (-r_z, -r_y)   -X: (r_z, -r_y)   +Y: (r_x, r_z)
//   -Y: (r_x, -r_z)               +Z: (r_x, -r_y)   -Z: (-r_x, -r_y),
// s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2. Texel (i, j) of a face, i, j in [0, N), is
// column i along s and row j along t, centred at s = (i + 1/2) / N, t = (j + 1/2) / N.
//
// Storage: one 2-D float texture (an atlas of 3 x 2 faces), not a GL cube map: each face carries a
// one-texel apron (i, j = -1 and N) holding the field at the centres just beyond the face's edge,
// on the same face's grid (its gnomonic coordinates extend past +-1). Bilinear filtering then never
// mixes two faces' grids, so the seams are as accurate as the middle of a face; llvmpipe's cube
// maps clamp at the face edges (measured: errors of gradient x half a texel there).
//
// Accuracy (what a drawn pixel may differ from the field). At a point x inside the square of four
// texel centres of one face, the bilinear value differs from the field f by at most
//   (h^2 / 8) (max |f_ss| + max |f_tt|),   h = 1/N,
// the maxima of the second derivatives of f in the face coordinates over that square (the error of
// linear interpolation in s, then in t). f is smooth everywhere except at the antipode of a mean,
// where Log_mu is not (a cone, or a jump for an anisotropic covariance); there the bound is large
// and honest rather than small and wrong. interpolation_bound() estimates it from the baked values:
// h^2 f_ss is the second difference of neighbouring texels, taken as the largest over the 4 x 4
// texels around x, doubled for the variation within a cell. Add the float rounding of the stored
// values (2^-24 |f|) and of the field's single-precision terms (scene.hpp), which the tests measure.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "render/scene.hpp"

namespace riemlab::render {

// 6 x 256 x 256 = 393,216 texels (399,384 with the aprons): a texel spans 0.45 degrees at a face's
// centre (less at its rim).
inline constexpr int kFieldFaceSize = 256;
// The explorer's bake while a drag changes the field every frame: 6 x 96 x 96 = 55,296 texels
// (a seventh of the full bake's work and upload), a texel spanning 1.2 degrees at a face's centre.
inline constexpr int kDraftFieldFaceSize = 96;

// Where a direction falls on the cube map: its face (0..5) and face coordinates s, t in [0, 1].
struct CubeCoordinate {
  int face = 0;
  double s = 0.5, t = 0.5;
};
CubeCoordinate cube_coordinate(const Eigen::Vector3d& direction);

// The unit direction of face coordinates (s, t) on `face`: the inverse of cube_coordinate.
Eigen::Vector3d cube_direction(int face, double s, double t);

// The field's values at every texel centre, aprons included, in the atlas's layout.
struct FieldGrid {
  int face_size = 0;          // N
  int width = 0, height = 0;  // the atlas: 3 (N + 2) x 2 (N + 2)
  std::vector<float> values;  // width * height, row by row (bottom row first, as GL uploads)

  // The atlas texel of texel (i, j) of `face`, i, j in [-1, N] (the aprons at -1 and N).
  int atlas_x(int face, int i) const { return (face % 3) * (face_size + 2) + 1 + i; }
  int atlas_y(int face, int j) const { return (face / 3) * (face_size + 2) + 1 + j; }
  float at(int face, int i, int j) const {
    return values[static_cast<std::size_t>(atlas_y(face, j)) * width + atlas_x(face, i)];
  }
  // The bilinear value at a direction, as the shader filters the atlas (GL_LINEAR).
  double bilinear(const Eigen::Vector3d& direction) const;
  // An estimate of |bilinear - field| at the direction (see the header comment).
  double interpolation_bound(const Eigen::Vector3d& direction) const;
};

// The field at a point of S^2 in double precision, term by term as scene.hpp defines it:
// constant - 1/2 u^T precision u with u = Log_e(rotation^T x), summed or log-sum-exp'd. At the
// antipode of a term's mean (where Log has no direction) u is taken along the first tangent axis.
double field_value(const SphereField& field, const Eigen::Vector3d& x);

// The field at every texel centre of an N x N-per-face cube map (and its aprons), with the engine's vectorised S^2
// kernels (Log_mu and the quadratic form of eq. 6, engine/gaussian/batch.hpp) on `threads` threads
// of the engine's pool (0: every hardware thread). Throws std::invalid_argument for N < 2 or more
// than kMaxFieldTerms terms.
FieldGrid bake_field(const SphereField& field, int face_size = kFieldFaceSize, int threads = 0);

}  // namespace riemlab::render
