// Where a figure that tips over sideways comes to rest: the roll about its forward axis at
// which it lies still on the ground, found as a rigid body settles slowly (quasi-statically).
// Seen from the front, the figure is the convex hull of its collision shapes (boxes by
// their corners, cylinders and spheres by 32 points around each rim); pushed over its
// outermost sole edge on one side, it rolls about that point until the next hull point
// touches the ground, and rests there if its centre of mass lies between the two contacts,
// else it rolls on about the new one (the dive's push is assumed to carry it over its sole
// edge to that first contact: a figure whose centre of mass is still inside the edge there
// is reported resting, where a real one would rock back). The keeper's dive ends in this
// pose (sim/episode/keeper_agent.cpp), so a lying body rests on what it would rest on: a
// pose propped on a hand leaves the gap under its torso that a real one would. Only the
// angle is used: the keeper turns about the line under its pelvis, not about each contact,
// and lies about 0.19 m short of where a rolling body would (docs/realism.md).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "robot/robot_model.hpp"

namespace spotkick::robot {

/// The roll (rad, > 0) about its x axis at which MODEL posed at ROOT_FROM_LINK (indexed like
/// the model's links; root frame x forward, y left, z up) rests, tipped toward its own +y
/// when TOWARD_LEFT, else -y. Throws InputError when the model has no collision shapes or
/// no mass, or the figure would roll on past half a turn.
double side_rest_tilt(const RobotModel& model, const std::vector<Eigen::Isometry3d>& root_from_link,
                      bool toward_left);

/// Points of MODEL's collision shapes at FRAME_FROM_LINK, in FRAME (what side_rest rolls).
std::vector<Eigen::Vector3d> collision_points(
    const RobotModel& model, const std::vector<Eigen::Isometry3d>& frame_from_link);

/// The centre of mass of MODEL at FRAME_FROM_LINK, in FRAME.
Eigen::Vector3d centre_of_mass(const RobotModel& model,
                               const std::vector<Eigen::Isometry3d>& frame_from_link);

}  // namespace spotkick::robot
