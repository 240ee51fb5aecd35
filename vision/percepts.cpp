#include "vision/percepts.hpp"

#include <cmath>

namespace spotkick::vision {

namespace {

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

// Finite numbers, a radius that is not negative, confidence 0 when not seen.
bool BallPercept::verify() const {
  if (!finite(position_m) || !finite(image_center_px)) return false;
  if (!std::isfinite(image_radius_px) || image_radius_px < 0) return false;
  if (!std::isfinite(confidence) || confidence < 0 || confidence > 1) return false;
  if (status == SeenStatus::not_seen && confidence != 0) return false;
  return true;
}

// Finite feet; the left post lies left of (larger y than) the right one; a post of
// unknown side only when no side is known.
bool GoalPercept::verify() const {
  if (!finite(left_post_m) || !finite(right_post_m) || !finite(unknown_post_m)) return false;
  const bool left = left_post == SeenStatus::seen;
  const bool right = right_post == SeenStatus::seen;
  if (left && right && !(left_post_m.y() > right_post_m.y())) return false;
  if (unknown_post == SeenStatus::seen && (left || right)) return false;
  return true;
}

// Finite position and a half width that is not negative (positive when seen).
bool KeeperPercept::verify() const {
  if (!finite(position_m) || !std::isfinite(half_width_m) || half_width_m < 0) return false;
  if (status == SeenStatus::seen && !(half_width_m > 0)) return false;
  return true;
}

}  // namespace spotkick::vision
