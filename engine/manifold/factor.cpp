// The default batch forms of a factor's prepared maps: a loop over the points (factor.hpp).
#include <string>

#include "engine/errors.hpp"
#include "engine/manifold/factor.hpp"

namespace riemlab {
void Factor::log_at_many(const double* state, const double* x, double* v, Eigen::Index n,
                         bool check, std::string_view operation, Eigen::Index first) const {
  const int a = ambient_dim(), d = dim();
  for (Eigen::Index i = 0; i < n; ++i)
    detail::at_index(operation, first + i, [&] { log_at(state, x + a * i, v + d * i, check); });
}

void Factor::exp_at_many(const double* state, const double* v, double* x, Eigen::Index n,
                         std::string_view operation, Eigen::Index first) const {
  const int a = ambient_dim(), d = dim();
  for (Eigen::Index i = 0; i < n; ++i)
    detail::at_index(operation, first + i, [&] { exp_at(state, v + d * i, x + a * i); });
}

}  // namespace riemlab
