// Extern declarations of the Riemannian Gaussian (gaussian/gaussian.hpp, eq. 6) for the
// manifolds of manifolds.hpp, compiled once in the .cpp files named below, beside this file.
// Included at the end of engine/gaussian/gaussian.hpp.
#pragma once

#include "engine/gaussian/gaussian.hpp"
#include "engine/instantiations/manifolds.hpp"

namespace riemlab {

// gaussian_spheres.cpp: the Gaussian on S^2, S^3 and R^1 x S^2
extern template class Gaussian<S2>;
extern template class Gaussian<S3>;
extern template class Gaussian<instantiated::R1xS2>;

// gaussian_euclidean.cpp: the Gaussian on R^1 and R^3
extern template class Gaussian<R1>;
extern template class Gaussian<R3>;

// gaussian_poses.cpp: the Gaussian on the bimanual poses and their input part
extern template class Gaussian<instantiated::Bimanual>;
extern template class Gaussian<instantiated::BimanualInput>;

}  // namespace riemlab
