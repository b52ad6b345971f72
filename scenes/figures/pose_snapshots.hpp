// Fig. 6's snapshots (fig_bimanual_reproduction.cpp), internal to the figures: a bimanual pose
// drawn as the two hands' frames with a line between them, and columns of such snapshots stacked
// down one panel, with the camera fitted to hold them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "engine/bimanual/bimanual.hpp"
#include "render/scene.hpp"

namespace riemlab::figures::detail {

// A snapshot: one pose drawn as the two hands' frames, with a gray line between the hands.
struct Snapshot {
  bimanual::Pose pose;  // what is drawn
  S3::Point ghost;      // a second right orientation drawn thin and gray (the demonstrated one)
  bool has_ghost = false;
  std::string note;     // written at the left of the snapshot
  float note_size = 20.0f;
  bool name_hands = false;  // label the hands L and R
};

// Where the hands (left, right) were drawn, per column and snapshot.
using Origins = std::vector<std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>>;

// Columns of snapshots side by side in one panel, each column stacked down the screen, with a
// heading over each column; the camera (its viewing direction from the scene file) is centred on
// them and sized to hold them between `top` and `bottom` (design pixels of the panel, 1024 high:
// under the headings, above the notes). The snapshots are at least `spacing` metres apart, more
// when the columns' width leaves height to spare, so that the stacks fill the height (`spacing`
// is set to the one drawn). Axes are `length` metres long; the panel is `aspect` times as wide as
// high.
Origins draw_columns(render::Scene& scene, const std::vector<std::vector<Snapshot>>& columns,
                     const std::vector<std::string>& headings, double length, double& spacing, double aspect,
                     double top, double bottom);

}  // namespace riemlab::figures::detail
