// `riemlab demo`: a headless tour of the engine on S^2. Prints the product of two Gaussians
// (eqs. 12-15) and the conditioning of a Gaussian on R^1 x S^2 on time (eqs. 16-18), with and
// without parallel transport, each with its Gauss-Newton report.
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "engine/riemlab.hpp"

namespace riemlab::app {

namespace {

void print_gaussian(const char* label, const Gaussian<S2>& g) {
  std::printf("  %-28s mean %s\n  %-28s covariance %s\n", label, format(g.mean()).c_str(), "",
              format(g.covariance()).c_str());
}

S2::Point unit(double x, double y, double z) { return S2::Point(x, y, z).normalized(); }

}  // namespace

void check_demo_arguments(Args args) {
  if (!args.empty()) {
    throw cli::UsageError("takes no arguments, got '" + std::string(args.front()) + "'");
  }
}

int run_demo(Args args) {
  check_demo_arguments(args);
  std::printf("riemlab demo: Gaussian product and conditioning on S^2 (Zeestraten et al. 2017)\n\n");

  // Two Gaussians on S^2 whose tangent spaces are far apart, so that transport matters.
  const std::vector<Gaussian<S2>> factors = {
      Gaussian<S2>(unit(0.6, -0.3, 0.75), (S2::Matrix() << 0.08, 0.03, 0.03, 0.02).finished()),
      Gaussian<S2>(unit(-0.5, 0.4, 0.75), (S2::Matrix() << 0.03, -0.01, -0.01, 0.06).finished())};
  std::printf("Product of two Gaussians (Table II, row 2)\n");
  print_gaussian("factor 1", factors[0]);
  print_gaussian("factor 2", factors[1]);
  for (bool transport : {true, false}) {
    ProductOptions<S2> options;
    options.parallel_transport = transport;
    options.gauss_newton.throw_if_not_converged = false;
    const Estimate<S2> p = product(factors, options);
    print_gaussian(transport ? "product (with transport)" : "product (without transport)",
                   p.gaussian);
    std::printf("  %-28s %s\n", "", p.report.to_string().c_str());
    std::printf("  %-28s true log-likelihood (eq. 12) at the mean: %.6f\n\n", "",
                product_log_likelihood<S2>(factors, p.gaussian.mean()));
  }

  // A joint Gaussian on R^1 x S^2 (time and a point on the sphere), conditioned on time. Time
  // has variance 1 and correlates with the two tangent coordinates (0.67 and 0.63), so the
  // conditioned mean moves about 0.3 rad across t = -1.5 .. 1.5. The covariance is positive
  // definite: so is the S^2 block less the time part, [[0.05, -0.03], [-0.03, 0.0975]], which is
  // Lambda_OO^-1, the conditioned covariance at the mean before transport (Sec. III-B, eq. 18).
  using RS2 = Product<R1, S2>;
  RS2::Point mu;
  mu << 0.0, unit(0.2, -0.4, 0.9);
  RS2::Matrix sigma;
  sigma << 1.0, 0.2, 0.25,  //
      0.2, 0.09, 0.02,      //
      0.25, 0.02, 0.16;
  const Gaussian<RS2> joint(mu, sigma);
  std::printf("Conditioning N(x | t) on R1 x S2 (Table II, row 3), mean %s\n",
              format(joint.mean()).c_str());
  for (bool transport : {true, false}) {
    ConditionOptions options;
    options.parallel_transport = transport;
    options.gauss_newton.throw_if_not_converged = false;
    const Conditioner<RS2, 0> given_time(joint, options);
    std::printf(" %s parallel transport:\n", transport ? "with" : "without");
    for (double t : {-1.5, 0.0, 1.5}) {
      const Estimate<S2> c = given_time(R1::Point(t));
      std::printf("  t = %+4.1f  mean %s  %s\n", t, format(c.gaussian.mean()).c_str(),
                  c.report.to_string().c_str());
    }
  }
  return 0;
}

}  // namespace riemlab::app
