#include "behavior/keeper/keeper_belief.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::behavior {

void KeeperBelief::update(const KeeperInput& in, const FieldInfo& field) {
  time_s = in.time_s;
  pose = in.pose;
  const vision::BallPercept& b = in.percepts.ball;
  // Down (diving, lying, getting up) its camera's pose is unknown: sightings are dropped.
  if (in.frame && !in.down && b.status == vision::SeenStatus::seen) {
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    const Eigen::Vector2d z(pose.x + c * b.position_m.x() - s * b.position_m.y(),
                            pose.y + s * b.position_m.x() + c * b.position_m.y());
    tracker.update(in.percepts.time_s, z, b.position_m.norm());
  }
  tracker.predict_to(time_s);
  seen_recently = tracker.tracking() && time_s - tracker.last_update_s() <= lost_s;
  ball.reset();
  crossing.reset();
  if (!tracker.tracking()) return;
  ball = tracker.position();
  crossing = tracker.crossing(field.goal_line_x_m);
}

double bisector_y(const Eigen::Vector2d& ball, const FieldInfo& field, double reach_y) {
  const double h = field.goal_half_width_m;
  const double to_left = (Eigen::Vector2d(field.goal_line_x_m, h) - ball).norm();
  const double to_right = (Eigen::Vector2d(field.goal_line_x_m, -h) - ball).norm();
  // The bisector divides the mouth in the ratio of the two sides (the angle bisector theorem).
  const double y = h - 2.0 * h * to_left / (to_left + to_right);
  return std::clamp(y, -reach_y, reach_y);
}

}  // namespace spotkick::behavior
