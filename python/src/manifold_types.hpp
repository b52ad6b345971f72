// The names the module's manifold list (python/CMakeLists.txt) writes types with: R1 ... R6, S2,
// S3 and riemlab::Product of them.
#pragma once

#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"
#include "engine/manifold/sphere2.hpp"
#include "engine/manifold/sphere3.hpp"

namespace riemlab {

using R4 = Euclidean<4>;
using R5 = Euclidean<5>;
using R6 = Euclidean<6>;

}  // namespace riemlab
