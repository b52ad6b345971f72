// Explicit instantiations of the product of Gaussians (gaussian/product.hpp, eqs. 12-15)
// for the manifolds of manifolds.hpp (declared extern in product_extern.hpp).
#include "engine/gaussian/product.hpp"

namespace riemlab {

template Estimate<S2> product<S2>(std::span<const Gaussian<S2>>, const ProductOptions<S2>&);
template Estimate<S2> product<S2>(const std::vector<Gaussian<S2>>&, const ProductOptions<S2>&);
template Estimate<S3> product<S3>(std::span<const Gaussian<S3>>, const ProductOptions<S3>&);
template Estimate<S3> product<S3>(const std::vector<Gaussian<S3>>&, const ProductOptions<S3>&);
template Estimate<instantiated::R1xS2> product<instantiated::R1xS2>(
    std::span<const Gaussian<instantiated::R1xS2>>, const ProductOptions<instantiated::R1xS2>&);
template Estimate<instantiated::R1xS2> product<instantiated::R1xS2>(
    const std::vector<Gaussian<instantiated::R1xS2>>&, const ProductOptions<instantiated::R1xS2>&);

}  // namespace riemlab
