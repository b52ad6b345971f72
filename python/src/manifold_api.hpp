// manifold_api<M>(): the one ManifoldApi of a supported manifold type M, for code that holds an
// engine object of type M (erased_*.hpp, bind_toy.cpp), kSupported<M>, whether M is one, and
// kConditionalParts<M>, in how many parts its conditioning and GMR code is compiled.
// There is no general definition of manifold_api: each supported M has an explicit
// specialization, declared here (python/generated/manifold_declarations.hpp, generated from the
// list in python/CMakeLists.txt) and defined in the unit that instantiates M's core part, so a
// type that is not supported fails to link.
#pragma once

#include "python/src/erased.hpp"
#include "python/src/manifold_types.hpp"

namespace riemlab::python {

template <class M>
const ManifoldApi& manifold_api();

template <class M>
inline constexpr bool kSupported = false;

// How many translation units a supported product's conditioning and GMR code is spread over
// (erased_splits.hpp).
template <class M>
inline constexpr unsigned kConditionalParts = 1;

}  // namespace riemlab::python

#include "python/generated/manifold_declarations.hpp"
