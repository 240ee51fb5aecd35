#include "behavior/option.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::behavior {

robot::HeadRequest look_at(const WorldBelief& belief, const Eigen::Vector2d& field_point,
                           double z_m, double camera_height_m) {
  const Eigen::Vector2d rel = belief.to_robot(field_point);
  robot::HeadRequest h;
  h.pan_rad = std::atan2(rel.y(), rel.x());
  h.tilt_rad = std::atan2(camera_height_m - z_m, std::max(0.05, rel.norm()));
  return h;
}

robot::HeadRequest look_at_ball(const WorldBelief& belief, const FieldInfo& field,
                                double camera_height_m) {
  if (!belief.ball) return robot::HeadRequest{};
  return look_at(belief, *belief.ball, field.ball_radius_m, camera_height_m);
}

robot::HeadRequest scan_head(double t_s) {
  robot::HeadRequest h;
  h.pan_rad = 1.5 * std::sin(2.0 * M_PI * t_s / 4.0);
  h.tilt_rad = std::fmod(t_s, 4.0) < 2.0 ? 0.35 : 0.85;
  return h;
}

robot::MotionRequest stand() { return robot::MotionRequest{}; }

robot::MotionRequest walk(const robot::WalkRequest& w) {
  robot::MotionRequest m;
  m.kind = robot::MotionRequest::Kind::walk;
  m.walk = w;
  return m;
}

}  // namespace spotkick::behavior
