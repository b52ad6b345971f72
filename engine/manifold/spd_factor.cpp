// SPD(n), the n x n symmetric positive definite matrices with the affine-invariant metric
// <U, V>_S = tr(S^-1 U S^-1 V), as a factor of a run-time manifold (beyond the paper; the maps
// of Table I in closed form, docs/conventions.md "SPD(n)").
//
// A point is the n * n entries of S, row-major; the origin e is the identity. A tangent vector U
// at g (a symmetric matrix) has the coordinates u = mandel(g^-1/2 U g^-1/2): the whitened tangent
// W = g^-1/2 U g^-1/2 in the Mandel order, its diagonal W_00 ... W_n-1,n-1 first, then each
// superdiagonal k = 1 ... n-1 (W_0k, W_1,k+1, ...), times sqrt(2). The basis at g is
// g^1/2 E_k g^1/2 (E_k the symmetric unit matrices), orthonormal for the metric, so |u| is the
// length of U and |Log_g(x)| the geodesic distance ||logm(g^-1/2 x g^-1/2)||_F. With the action
//   A_g^h(p) = h^1/2 g^-1/2 p g^-1/2 h^1/2      (an isometry taking g to h; e -> g is g^1/2 p g^1/2)
// eqs. (1)-(2) read
//   Exp_g(u) = A_e^g(Exp_e(u)) = g^1/2 expm(W) g^1/2,
//   Log_g(x) = Log_e(A_g^e(x)) = mandel(logm(g^-1/2 x g^-1/2)),
// and parallel transport along the geodesic from g to h moves U to E U E^T, E = (h g^-1)^1/2,
// which in these coordinates is the congruence W -> F W F^T by the orthogonal
//   F = h^-1/2 E g^1/2 = h^-1/2 g^1/2 (g^-1/2 h g^-1/2)^1/2       (the analogue of eq. 4),
// an orthogonal matrix on the coordinates. Every square root, exponential and logarithm is one
// symmetric eigendecomposition (symmetric_function.hpp); the prepared state at g holds g^1/2 and
// g^-1/2, so that log_at and exp_at cost one eigendecomposition each.
#include <memory>
#include <string>

#include "engine/errors.hpp"
#include "engine/manifold/factor.hpp"
#include "engine/manifold/manifold.hpp"

namespace riemlab {
namespace spd_detail {
FactorPtr make_spd2();
FactorPtr make_spd3();
FactorPtr make_spd_n(int n);
}  // namespace spd_detail

FactorPtr spd_factor(int n) {
  if (n < 1 || n > kMaxSpdSize) {
    std::string message = "SPD(n) needs 1 <= n <= ";
    message += std::to_string(kMaxSpdSize);
    message += ", got SPD";
    message += std::to_string(n);
    throw DimensionError(message);
  }
  if (n == 2) {
    static const FactorPtr spd2 = spd_detail::make_spd2();
    return spd2;
  }
  if (n == 3) {
    static const FactorPtr spd3 = spd_detail::make_spd3();
    return spd3;
  }
  return spd_detail::make_spd_n(n);
}

}  // namespace riemlab
