// A kick as a keyframe motion: the kicking ankle follows a Cartesian path (lift back, fast
// swing forward at sole height just above the ground, follow through, return) that is turned
// into leg joint keyframes through leg IK when the motion is made. The gait generator writes
// these keys into assets/motions/kick_{left,right}.yaml (strength 1), which the GaitPlayer
// plays; at() remains for tests and tools that want the path without a file.
#pragma once

#include <vector>

#include "robot/kinematics.hpp"
#include "robot/motion_request.hpp"

namespace spotkick::robot {

struct KickShape {
  double back_m = 0.06;           ///< ankle behind the hip at the top of the back swing
  double reach_m = 0.11;          ///< ankle ahead of the hip at the end of the swing
  double lift_m = 0.04;           ///< ankle lift at the top of the back swing
  double contact_lift_m = 0.012;  ///< sole above the ground at the end of the swing
  double wind_up_s = 0.25;        ///< lift and swing back
  double swing_s = 0.10;          ///< the fast forward swing at strength 1
  double follow_s = 0.20;         ///< follow through
  double return_s = 0.40;         ///< back to standing
  double key_spacing_s = 0.01;    ///< keyframe spacing
};

class KickMotion {
 public:
  KickMotion() = default;
  /// Keys for a kick with FOOT at STRENGTH (0.3..1: the swing lasts swing_s / strength),
  /// the pelvis at HIP_HEIGHT_M. Throws InputError when a key is out of reach or limits.
  static KickMotion make(const RobotModel& model, const LegGeometry& leg, Foot foot,
                         double hip_height_m, double strength, const KickShape& shape = {});

  /// Leg angles at time T (clamped to the motion).
  LegAngles at(double t) const;
  double duration() const { return times_.empty() ? 0.0 : times_.back(); }
  size_t key_count() const { return times_.size(); }
  /// Key times (s), leg angles, and whether the interval ending at a key is the fast swing.
  const std::vector<double>& times() const { return times_; }
  const std::vector<LegAngles>& keys() const { return keys_; }
  const std::vector<bool>& swing() const { return swing_; }

 private:
  std::vector<double> times_;
  std::vector<LegAngles> keys_;
  std::vector<bool> swing_;
};

}  // namespace spotkick::robot
