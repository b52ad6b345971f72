// Extern declarations of the task parameters of a frame (mixture/task_parameters.hpp, eqs. 26-27)
// for the manifolds of manifolds.hpp, compiled once in task_parameters.cpp beside this file.
// Included at the end of engine/mixture/task_parameters.hpp.
#pragma once

#include "engine/mixture/task_parameters.hpp"
#include "engine/instantiations/manifolds.hpp"

namespace riemlab {

extern template class TaskParameters<S2>;
extern template class TaskParameters<instantiated::R1xS2>;

}  // namespace riemlab
