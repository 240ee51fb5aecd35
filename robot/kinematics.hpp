// Forward kinematics of the humanoid and analytic leg inverse kinematics, with Eigen.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "robot/robot_model.hpp"

namespace spotkick::robot {

/// Joint angles indexed like RobotModel::joints(), rad.
using JointAngles = std::vector<double>;

/// World (or any parent) pose of every link, indexed like RobotModel::links().
std::vector<Eigen::Isometry3d> forward_kinematics(const RobotModel& model, const JointAngles& q,
                                                  const Eigen::Isometry3d& parent_from_root);

/// Names of the six joints of one leg, hip to ankle; used to find them in a model.
struct LegJoints {
  int hip_yaw = -1, hip_roll = -1, hip_pitch = -1, knee = -1, ankle_pitch = -1, ankle_roll = -1;
  static LegJoints find(const RobotModel& model, char side);  ///< side 'l' or 'r'
};

/// Geometry of the leg read from the model (assumes the kicker's joint layout: yaw, roll and
/// pitch axes meeting at the hip; pitch and roll meeting at the ankle).
struct LegGeometry {
  Eigen::Vector3d hip_in_root = Eigen::Vector3d::Zero();  ///< m
  double thigh_m = 0.12;
  double shin_m = 0.12;
  double ankle_height_m = 0.035;  ///< ankle axis above the sole
  static LegGeometry from_model(const RobotModel& model, char side);
};

/// Six leg angles (hip yaw, roll, pitch, knee, ankle pitch, ankle roll), rad.
struct LegAngles {
  double hip_yaw = 0, hip_roll = 0, hip_pitch = 0, knee = 0, ankle_pitch = 0, ankle_roll = 0;
};

/// Angles that put the ankle at ANKLE_IN_ROOT with the sole parallel to the root's xy plane
/// and rotated by FOOT_YAW about z. nullopt when out of reach.
std::optional<LegAngles> leg_inverse_kinematics(const LegGeometry& leg,
                                                const Eigen::Vector3d& ankle_in_root,
                                                double foot_yaw);

/// Writes LEG's angles into Q at the indices of JOINTS.
void set_leg(JointAngles& q, const LegJoints& joints, const LegAngles& leg);

/// The first joint whose angle lies outside its limits (with TOLERANCE), or -1.
int first_joint_out_of_limits(const RobotModel& model, const JointAngles& q,
                              double tolerance = 1e-9);

}  // namespace spotkick::robot
