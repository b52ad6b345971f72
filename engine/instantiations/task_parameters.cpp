// Explicit instantiations of the task parameters of a frame (mixture/task_parameters.hpp,
// eqs. 26-27) for the manifolds of manifolds.hpp (declared extern in task_parameters_extern.hpp).
#include "engine/mixture/task_parameters.hpp"

namespace riemlab {

template class TaskParameters<S2>;
template class TaskParameters<instantiated::R1xS2>;

}  // namespace riemlab
