// Curves on and around S^2 computed with the engine, as point lists for render::Polyline.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "engine/typed/gaussian.hpp"
#include "engine/manifold/sphere2.hpp"

namespace riemlab::scenes {

// The geodesic from g to h: Exp_g(t Log_g(h)), t = 0 .. 1 (Table I), `samples` points.
std::vector<Eigen::Vector3f> geodesic(const Eigen::Vector3d& g, const Eigen::Vector3d& h,
                                      int samples = 64);

// The k-standard-deviation contour of a Gaussian in its tangent space, v(theta) = k L (cos, sin)
// with L L^T = Sigma, drawn on the tangent plane at the mean: mu + B v, B = R_e^mu B2 (eq. 5).
std::vector<Eigen::Vector3f> tangent_contour(const Gaussian<Sphere2>& gaussian, double k,
                                             int samples = 96);

// The same contour mapped onto the sphere: Exp_mu(v(theta)).
std::vector<Eigen::Vector3f> sphere_contour(const Gaussian<Sphere2>& gaussian, double k,
                                            int samples = 96);

}  // namespace riemlab::scenes
