// Checks that a scenario can be a penalty at all: the ball wholly in front of the goal line
// (so clear of the net and the posts, which stand behind it), clear of the keeper and the
// kicker; the kicker outside the goal. Each figure
// counts by the bounding box of its standing visuals (so a kicker turned 45 degrees is
// judged by a box slightly larger than its real footprint). Run when the episode model is
// loaded, since the figures' sizes come from the robot model.
#pragma once

#include "robot/motion_library.hpp"
#include "robot/robot_model.hpp"
#include "sim/episode/scenario.hpp"

namespace spotkick::sim {

/// Throws InputError naming the scenario file, the line of the section and the key.
void check_penalty_layout(const Scenario& scenario, const robot::RobotModel& robot,
                          const robot::MotionLibrary& motions);

}  // namespace spotkick::sim
