#include "behavior/option.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::behavior {

namespace {
constexpr double kCameraHeightM = 0.465;  // hip 0.23 + neck 0.19 + camera 0.045
}

robot::HeadRequest look_at(const WorldBelief& belief, const Eigen::Vector2d& field_point,
                           double z_m) {
  const Eigen::Vector2d rel = belief.to_robot(field_point);
  robot::HeadRequest h;
  h.pan_rad = std::atan2(rel.y(), rel.x());
  h.tilt_rad = std::atan2(kCameraHeightM - z_m, std::max(0.05, rel.norm()));
  return h;
}

robot::HeadRequest look_at_ball(const WorldBelief& belief, const FieldInfo& field) {
  if (!belief.ball) return robot::HeadRequest{};
  return look_at(belief, *belief.ball, field.ball_radius_m);
}

robot::MotionRequest stand() { return robot::MotionRequest{}; }

robot::MotionRequest walk(const robot::WalkRequest& w) {
  robot::MotionRequest m;
  m.kind = robot::MotionRequest::Kind::walk;
  m.walk = w;
  return m;
}

}  // namespace spotkick::behavior
