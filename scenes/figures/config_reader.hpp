// Typed reading of a figure's parameters from its scene file. Every reader names the JSON path
// of a bad value in its exception (json::TypeError for a wrong type or length, DomainError for a
// value that is not a point). Matrices and covariances are read as in scene files:
// scenes::read_matrix and scenes::read_covariance (scenes/json_fields.hpp).
#pragma once

#include <Eigen/Core>

#include "engine/io/json.hpp"
#include "render/camera.hpp"

namespace riemlab::figures {

// A point of S^2 written as any non-zero 3-vector: its direction is the point ([1, 0, 1] is 45
// degrees from the north pole towards x). Throws DomainError for a zero or non-finite vector.
Eigen::Vector3d read_sphere_point(const json::Value& v);

Eigen::VectorXd read_vector(const json::Value& v, int size);

// A number that must lie in [low, high].
double read_number_in(const json::Value& v, double low, double high);
// An integer that must lie in [low, high].
int read_integer_in(const json::Value& v, int low, int high);

// The camera of a scene file, in the scene files' format (scenes/camera_json.hpp):
// {"azimuth_deg", "elevation_deg", "distance", "target", "projection", "fov_deg", "ortho_height"}.
render::Camera read_camera(const json::Value& v);

}  // namespace riemlab::figures
