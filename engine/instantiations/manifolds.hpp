// The manifolds the engine's templates are compiled for once (engine/instantiations/): those the
// app uses, which the tests use most as well. The *_extern.hpp headers declare those
// instantiations extern, so that the translation units using them link to the copy compiled here
// instead of instantiating (and optimising) the same Gauss-Newton loops, Cholesky factorisations
// and eigensolvers again. Any other manifold or product still works: it is instantiated where it
// is used, as before. (Manifolds only a test or two use are left to them: compiling them here
// would cost `make run` more than it saves `make test`.)
//
// To add one: an extern line in the *_extern.hpp of each template it needs, and the matching line
// in the .cpp named there. (A declaration without its definition is a link error; a definition
// without its declaration only compiles slower.)
#pragma once

#include "engine/manifold/euclidean.hpp"
#include "engine/manifold/product.hpp"
#include "engine/manifold/sphere2.hpp"
#include "engine/manifold/sphere3.hpp"

namespace riemlab::instantiated {

using R1xS2 = Product<R1, S2>;              // time x S2: the toy example, Figs. 5 and 9, the GUI
using Bimanual = Product<R3, S3, R3, S3>;  // the bimanual pose manifold of Sec. IV (Figs. 6-8)
using BimanualInput = Product<R3, S3, R3>;  // its input part (x_L, q_L, x_R) in the pose model

}  // namespace riemlab::instantiated
