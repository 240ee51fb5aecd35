#include "robot/kinematics.hpp"
#include "tests/support/source_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace spotkick::robot {
namespace {

const std::string kKicker = std::string(SPOTKICK_SOURCE_DIR) + "/assets/robot/kicker.urdf";

TEST(ForwardKinematics, StraightLegPutsTheSoleAtTheSumOfTheLinkLengths) {
  const RobotModel m = RobotModel::load(kKicker);
  const JointAngles q(m.joints().size(), 0.0);
  const auto poses = forward_kinematics(m, q, Eigen::Isometry3d::Identity());
  // Hand-computed from the URDF: hip at y = 0.045, thigh 0.12, shin 0.12.
  const Eigen::Vector3d ankle = poses[m.link_index("l_foot")].translation();
  EXPECT_NEAR((ankle - Eigen::Vector3d(0, 0.045, -0.24)).norm(), 0, 1e-12);
  // Camera: neck 0.19 up, then 0.04 forward and 0.045 up in the head.
  const Eigen::Vector3d cam = poses[m.link_index("camera")].translation();
  EXPECT_NEAR((cam - Eigen::Vector3d(0.04, 0, 0.235)).norm(), 0, 1e-12);
}

TEST(ForwardKinematics, KneeAndHeadRotationsMatchHandComputedPoses) {
  const RobotModel m = RobotModel::load(kKicker);
  JointAngles q(m.joints().size(), 0.0);
  q[m.joint_index("r_knee")] = M_PI / 2;     // shin swings back to horizontal
  q[m.joint_index("head_tilt")] = M_PI / 2;  // look straight down
  q[m.joint_index("head_pan")] = M_PI / 2;   // after panning to the left
  const auto poses = forward_kinematics(m, q, Eigen::Isometry3d::Identity());
  // Knee at (0, -0.045, -0.12); R_y(90deg) * (0, 0, -0.12) = (-0.12, 0, 0).
  const Eigen::Vector3d ankle = poses[m.link_index("r_foot")].translation();
  EXPECT_NEAR((ankle - Eigen::Vector3d(-0.12, -0.045, -0.12)).norm(), 0, 1e-12);
  // Pan 90: head x axis points to +y; tilt 90 then turns the camera offset (0.04, 0, 0.045)
  // into (0.045, 0, -0.04) in the panned frame, i.e. (0, 0.045, -0.04) in the torso frame.
  const Eigen::Vector3d cam = poses[m.link_index("camera")].translation();
  EXPECT_NEAR((cam - Eigen::Vector3d(0, 0.045, 0.19 - 0.04)).norm(), 0, 1e-12);
}

TEST(LegInverseKinematics, RoundTripThroughForwardKinematicsTo1e6) {
  const RobotModel m = RobotModel::load(kKicker);
  for (char side : {'l', 'r'}) {
    const LegGeometry g = LegGeometry::from_model(m, side);
    const LegJoints j = LegJoints::find(m, side);
    const int foot = m.joints()[j.ankle_roll].link;
    for (double dx : {-0.08, 0.0, 0.05, 0.1})
      for (double dy : {-0.03, 0.0, 0.04})
        for (double z : {-0.16, -0.195, -0.21})
          for (double yaw : {-0.3, 0.0, 0.25}) {
            const Eigen::Vector3d target = g.hip_in_root + Eigen::Vector3d(dx, dy, z);
            const auto a = leg_inverse_kinematics(g, target, yaw);
            ASSERT_TRUE(a.has_value()) << dx << " " << dy << " " << z;
            JointAngles q(m.joints().size(), 0.0);
            set_leg(q, j, *a);
            const Eigen::Isometry3d pose =
                forward_kinematics(m, q, Eigen::Isometry3d::Identity())[foot];
            EXPECT_LT((pose.translation() - target).norm(), 1e-6);
            // Sole flat and yawed by YAW.
            const Eigen::Matrix3d want =
                Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            EXPECT_LT((pose.linear() - want).norm(), 1e-6);
          }
  }
}

TEST(LegInverseKinematics, OutOfReachIsNullopt) {
  const RobotModel m = RobotModel::load(kKicker);
  const LegGeometry g = LegGeometry::from_model(m, 'l');
  EXPECT_FALSE(leg_inverse_kinematics(g, g.hip_in_root + Eigen::Vector3d(0, 0, -0.30), 0));
  EXPECT_DOUBLE_EQ(g.ankle_height_m, 0.035);
}

TEST(JointLimits, FirstJointOutOfLimitsFindsTheViolation) {
  const RobotModel m = RobotModel::load(kKicker);
  JointAngles q(m.joints().size(), 0.0);
  EXPECT_EQ(first_joint_out_of_limits(m, q), -1);
  q[m.joint_index("l_knee")] = -0.1;  // knees do not bend backward
  EXPECT_EQ(first_joint_out_of_limits(m, q), m.joint_index("l_knee"));
}

}  // namespace
}  // namespace spotkick::robot
