#include "behavior/world_belief.hpp"

#include <cmath>

namespace spotkick::behavior {

void WorldBelief::update(const BehaviorInput& in, bool head_on_ball) {
  robot = in.odometry;
  if (in.percepts.ball.status == vision::SeenStatus::seen) {
    ball = to_field(in.percepts.ball.position_m);
    frames_since_ball = 0;
  } else if (head_on_ball && frames_since_ball < (1 << 20)) {
    ++frames_since_ball;
  }
  if (in.percepts.keeper.status == vision::SeenStatus::seen) {
    keeper = to_field(in.percepts.keeper.position_m);
    keeper_half_width_m = in.percepts.keeper.half_width_m;
  }
}

Eigen::Vector2d WorldBelief::to_robot(const Eigen::Vector2d& field) const {
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  const Eigen::Vector2d d = field - Eigen::Vector2d(robot.x, robot.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Eigen::Vector2d WorldBelief::to_field(const Eigen::Vector2d& r) const {
  const double c = std::cos(robot.yaw), s = std::sin(robot.yaw);
  return {robot.x + c * r.x() - s * r.y(), robot.y + s * r.x() + c * r.y()};
}

}  // namespace spotkick::behavior
