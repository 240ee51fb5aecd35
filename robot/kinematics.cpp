#include "robot/kinematics.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace spotkick::robot {

std::vector<Eigen::Isometry3d> forward_kinematics(const RobotModel& model, const JointAngles& q,
                                                  const Eigen::Isometry3d& parent_from_root) {
  SPOTKICK_ASSERT(q.size() == model.joints().size());
  const std::vector<Link>& links = model.links();
  std::vector<Eigen::Isometry3d> poses(links.size());
  for (size_t i = 0; i < links.size(); ++i) {
    const Link& link = links[i];
    Eigen::Isometry3d t =
        link.parent < 0 ? parent_from_root : poses[link.parent] * link.parent_from_joint;
    if (link.joint >= 0) t.rotate(Eigen::AngleAxisd(q[link.joint], link.axis));
    poses[i] = t;
  }
  return poses;
}

LegJoints LegJoints::find(const RobotModel& model, char side) {
  const std::string p(1, side);
  const std::string ctx = model.name() + " leg";
  LegJoints j;
  j.hip_yaw = model.require_joint(p + "_hip_yaw", ctx);
  j.hip_roll = model.require_joint(p + "_hip_roll", ctx);
  j.hip_pitch = model.require_joint(p + "_hip_pitch", ctx);
  j.knee = model.require_joint(p + "_knee", ctx);
  j.ankle_pitch = model.require_joint(p + "_ankle_pitch", ctx);
  j.ankle_roll = model.require_joint(p + "_ankle_roll", ctx);
  return j;
}

LegGeometry LegGeometry::from_model(const RobotModel& model, char side) {
  const LegJoints j = LegJoints::find(model, side);
  const auto& links = model.links();
  const auto link_of = [&](int joint) { return links[model.joints()[joint].link]; };
  LegGeometry g;
  g.hip_in_root = link_of(j.hip_yaw).parent_from_joint.translation();
  g.thigh_m = -link_of(j.knee).parent_from_joint.translation().z();
  g.shin_m = -link_of(j.ankle_pitch).parent_from_joint.translation().z();
  // The sole is the bottom face of the foot's first collision box.
  const Link& foot = link_of(j.ankle_roll);
  if (foot.collisions.empty()) throw InputError(model.name() + ": foot link has no collision box");
  const Shape& sole = foot.collisions.front();
  g.ankle_height_m = -(sole.link_from_shape.translation().z() - 0.5 * sole.size.z());
  return g;
}

std::optional<LegAngles> leg_inverse_kinematics(const LegGeometry& leg,
                                                const Eigen::Vector3d& ankle_in_root,
                                                double foot_yaw) {
  // Into the hip-yaw frame: the remaining chain is a roll then a planar pitch leg.
  const Eigen::Vector3d p =
      Eigen::AngleAxisd(-foot_yaw, Eigen::Vector3d::UnitZ()) * (ankle_in_root - leg.hip_in_root);
  LegAngles a;
  a.hip_yaw = foot_yaw;
  // R_x(roll) * (0, 0, -1) = (0, sin roll, -cos roll) points the leg plane at the ankle.
  a.hip_roll = std::atan2(p.y(), -p.z());
  const double down = std::hypot(p.y(), p.z());  // in the rolled leg plane
  const double reach = std::hypot(p.x(), down);
  const double l1 = leg.thigh_m, l2 = leg.shin_m;
  if (reach > l1 + l2 || reach < std::abs(l1 - l2) || reach < 1e-9) return std::nullopt;
  const double forward = std::atan2(p.x(), down);  // hip->ankle line, forward of straight down
  const double thigh_off =
      std::acos(std::clamp((l1 * l1 + reach * reach - l2 * l2) / (2 * l1 * reach), -1.0, 1.0));
  const double knee_bend =
      M_PI - std::acos(std::clamp((l1 * l1 + l2 * l2 - reach * reach) / (2 * l1 * l2), -1.0, 1.0));
  // R_y(pitch) * (0, 0, -1) = (-sin pitch, 0, -cos pitch): positive pitch swings the foot back.
  a.hip_pitch = -(forward + thigh_off);
  a.knee = knee_bend;
  a.ankle_pitch = -(a.hip_pitch + a.knee);  // sole parallel to the ground
  a.ankle_roll = -a.hip_roll;
  return a;
}

void set_leg(JointAngles& q, const LegJoints& j, const LegAngles& a) {
  q[j.hip_yaw] = a.hip_yaw;
  q[j.hip_roll] = a.hip_roll;
  q[j.hip_pitch] = a.hip_pitch;
  q[j.knee] = a.knee;
  q[j.ankle_pitch] = a.ankle_pitch;
  q[j.ankle_roll] = a.ankle_roll;
}

int first_joint_out_of_limits(const RobotModel& model, const JointAngles& q, double tolerance) {
  for (size_t i = 0; i < model.joints().size(); ++i) {
    const Joint& j = model.joints()[i];
    if (q[i] < j.lower_rad - tolerance || q[i] > j.upper_rad + tolerance)
      return static_cast<int>(i);
  }
  return -1;
}

}  // namespace spotkick::robot
