// The bimanual results as JSON (the numbers a figure shows are written beside its picture).
// Vectors are arrays of numbers, matrices arrays of rows, quaternions w first; every object
// carries its units where they are not obvious.
#pragma once

#include "engine/bimanual/box_statistics.hpp"
#include "engine/bimanual/crossval.hpp"
#include "engine/bimanual/figure_data.hpp"
#include "engine/io/json.hpp"

namespace riemlab::bimanual {

// {count, minimum, lower_quartile, median, upper_quartile, maximum, lower_whisker,
//  upper_whisker, whisker_reach_iqr, far_outlier_reach_iqr, outliers: [{index, value, far}]}
json::Value to_json(const BoxStatistics& box);

// {design, threads, demonstrations: [{index, id, location}], splits: [{index, training,
//  validation, error, disjoint_locations, validation_samples, mle_iterations,
//  max_condition_iterations}], errors: [...], box: {...}}; `error` in rad (S^3 tangent norm).
json::Value to_json(const CrossvalResult& result);

// {blocks, reproduction_blocks, covariance, correlation, left: {...}, right: {...}} (Fig. 8).
json::Value to_json(const PoseModelSummary& summary);

// {demonstration_id, time, demonstrated: [[14 numbers]...], reproduced, ...} (Fig. 6).
json::Value to_json(const Reproduction& reproduction);

}  // namespace riemlab::bimanual
