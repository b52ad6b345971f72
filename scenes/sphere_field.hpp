// A scalar field on S^2 made of Riemannian Gaussians, held as engine objects: evaluated here in
// double with the engine, and turned into the renderer's per-fragment form (render::SphereField).
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "engine/typed/gaussian.hpp"
#include "engine/manifold/sphere2.hpp"
#include "render/scene.hpp"

namespace riemlab::scenes {

enum class FieldKind {
  gaussian,  // log N(x; mu, Sigma) of one Gaussian (eq. 6)
  product,   // the true log-likelihood of a product, sum_p log N(x; mu_p, Sigma_p) (eq. 12)
  mixture,   // log sum_k pi_k N(x; mu_k, Sigma_k)
};

struct SphereFieldModel {
  FieldKind kind = FieldKind::product;
  std::vector<Gaussian<Sphere2>> gaussians;
  std::vector<double> weights;  // mixture only: pi_k, summing to 1 (set_weights normalises)

  // Sets the mixture's weights pi_k from positive, finite weights of any scale (divided by their
  // sum). Throws DomainError for a weight that is not positive and finite.
  void set_weights(std::vector<double> w);

  // The field at a point of S^2, with the engine (log_density). Throws DomainError at the
  // antipode of a mean, where Log is undefined.
  double value(const Eigen::Vector3d& x) const;
  // Smallest and largest value over the vertices of a sphere mesh (10,242 vertices; antipodes of
  // means skipped); with a camera, over the vertices it sees (the front of the sphere) only, or
  // the whole sphere if it sees none. A flat field (values too close to tell apart in float,
  // render::drawable_range) gets a range centred on its value. Throws DomainError if the field
  // is not finite or beyond render::kMaxFieldMagnitude.
  std::pair<double, double> range(const render::Camera* seen_by = nullptr) const;
  // The per-fragment form: per Gaussian R_e^mu, Sigma^-1, and log_normalizer (+ log pi_k).
  render::SphereField to_render() const;
};

}  // namespace riemlab::scenes
