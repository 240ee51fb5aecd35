// Axis-aligned bounds of a posed robot's visual shapes, for sizes that follow from the
// model rather than from a scenario key (the keeper's width, height and depth).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "robot/robot_model.hpp"

namespace spotkick::robot {

/// The box in FRAME that holds every visual of MODEL with its links at FRAME_FROM_LINK
/// (indexed like the model's links). Each shape counts by its own bounding box, so the result
/// is exact for boxes and a slight over-estimate for rotated cylinders and spheres.
Eigen::AlignedBox3d visual_bounds(const RobotModel& model,
                                  const std::vector<Eigen::Isometry3d>& frame_from_link);

}  // namespace spotkick::robot
