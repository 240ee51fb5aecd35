#include "robot/kick_motion.hpp"
#include "common/angles.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace spotkick::robot {

namespace {

struct Waypoint {
  double duration_s;
  Eigen::Vector3d ankle;  // relative to the standing ankle position
};

}  // namespace

KickMotion KickMotion::make(const RobotModel& model, const LegGeometry& leg, Foot foot,
                            double hip_height_m, double strength, const KickShape& shape) {
  strength = std::clamp(strength, 0.3, 1.0);
  const Eigen::Vector3d stand(leg.hip_in_root.x(), leg.hip_in_root.y(),
                              -(hip_height_m - leg.ankle_height_m));
  const std::vector<Waypoint> path = {
      {shape.wind_up_s, {-shape.back_m, 0, shape.lift_m}},
      {shape.swing_s / strength, {shape.reach_m, 0, shape.contact_lift_m}},
      {shape.follow_s, {shape.reach_m - 0.02, 0, shape.lift_m * 0.75}},
      {shape.return_s, {0, 0, 0}},
  };
  const LegJoints joints = LegJoints::find(model, foot == Foot::left ? 'l' : 'r');
  KickMotion m;
  double t0 = 0.0;
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  const auto add_key = [&](double t, const Eigen::Vector3d& offset, bool swing) {
    const auto angles = leg_inverse_kinematics(leg, stand + offset, 0.0);
    if (!angles) throw InputError("kick motion: ankle key out of reach at t=" + std::to_string(t));
    JointAngles q(model.joints().size(), 0.0);
    set_leg(q, joints, *angles);
    const int bad = first_joint_out_of_limits(model, q);
    if (bad >= 0)
      throw InputError("kick motion: joint '" + model.joints()[bad].name +
                       "' = " + std::to_string(q[bad]) + " rad outside its limits");
    m.times_.push_back(t);
    m.keys_.push_back(*angles);
    m.swing_.push_back(swing);
  };
  add_key(0.0, from, false);
  for (size_t p = 0; p < path.size(); ++p) {
    const Waypoint& w = path[p];
    const int n = std::max(1, static_cast<int>(std::ceil(w.duration_s / shape.key_spacing_s)));
    for (int i = 1; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      add_key(t0 + s * w.duration_s, from + cosine_ease(s) * (w.ankle - from), p == 1);
    }
    t0 += w.duration_s;
    from = w.ankle;
  }
  return m;
}

LegAngles KickMotion::at(double t) const {
  if (times_.empty()) return {};
  if (t <= times_.front()) return keys_.front();
  if (t >= times_.back()) return keys_.back();
  const size_t i = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin();
  const double s = (t - times_[i - 1]) / (times_[i] - times_[i - 1]);
  const LegAngles& a = keys_[i - 1];
  const LegAngles& b = keys_[i];
  const auto mix = [s](double x, double y) { return x + s * (y - x); };
  return {mix(a.hip_yaw, b.hip_yaw),         mix(a.hip_roll, b.hip_roll),
          mix(a.hip_pitch, b.hip_pitch),     mix(a.knee, b.knee),
          mix(a.ankle_pitch, b.ankle_pitch), mix(a.ankle_roll, b.ankle_roll)};
}

}  // namespace spotkick::robot
