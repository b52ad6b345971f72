// Fig. 6's third column (fig_bimanual_reproduction.cpp), internal to the figures: a reproduction
// outside the demonstrated area (Sec. IV: "This behavior generalizes outside the demonstration
// area"), by the Gaussian fitted to every demonstration; the data's generator supplies the inputs
// and the reference q_R there.
#pragma once

#include <Eigen/Core>

#include "scenes/figures/fig_bimanual.hpp"
#include "engine/bimanual/bimanual.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/io/json.hpp"

namespace riemlab::figures::detail {

// Where: parameters.new_location (a position in metres, not a point of S^2) and the generator's
// seed parameters.new_location_seed.
struct NewLocationPlace {
  Eigen::Vector3d place{0.92, -0.30, 0.10};
  int seed = 6;
  bool seed_given = false;  // the file gave new_location_seed
};

// parameters.new_location and parameters.new_location_seed, each optional.
NewLocationPlace read_new_location(const json::Value& p);

struct NewLocation {
  Eigen::Vector3d place{0.92, -0.30, 0.10};
  int seed = 6;
  bimanual::Demonstration demo;
  bimanual::Reproduction reproduction;
  double error = 0.0;         // its mean rotation error
  double inside_error = 0.0;  // the same model's over the demonstrated area
  double beyond = 0.0;        // metres outside the demonstrated locations' bounding box
};

// The reproduction at where.place (generator seed where.seed).
NewLocation reproduce_at_new_location(const NewLocationPlace& where, const BimanualData& data);

// Its numbers for the figure's JSON.
json::Value new_location_numbers(const NewLocation& n);

}  // namespace riemlab::figures::detail
