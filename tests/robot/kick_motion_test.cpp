#include "robot/kick_motion.hpp"
#include "tests/support/source_paths.hpp"

#include <gtest/gtest.h>

namespace spotkick::robot {
namespace {

const std::string kKicker = std::string(SPOTKICK_SOURCE_DIR) + "/assets/robot/kicker.urdf";

// Ankle position of the kicking foot at time T, through forward kinematics.
Eigen::Vector3d ankle_at(const RobotModel& m, const KickMotion& k, Foot f, double t) {
  JointAngles q(m.joints().size(), 0.0);
  const LegJoints j = LegJoints::find(m, f == Foot::left ? 'l' : 'r');
  set_leg(q, j, k.at(t));
  return forward_kinematics(m, q, Eigen::Isometry3d::Identity())[m.joints()[j.ankle_roll].link]
      .translation();
}

TEST(KickMotion, StartsAndEndsStandingAndSwingsFarForward) {
  const RobotModel m = RobotModel::load(kKicker);
  for (Foot f : {Foot::left, Foot::right}) {
    const LegGeometry g = LegGeometry::from_model(m, f == Foot::left ? 'l' : 'r');
    const KickMotion k = KickMotion::make(m, g, f, 0.23, 1.0);
    const KickShape shape;
    EXPECT_NEAR(k.duration(), shape.wind_up_s + shape.swing_s + shape.follow_s + shape.return_s,
                1e-9);
    const Eigen::Vector3d stand(g.hip_in_root.x(), g.hip_in_root.y(), -(0.23 - 0.035));
    EXPECT_LT((ankle_at(m, k, f, 0.0) - stand).norm(), 1e-9);
    EXPECT_LT((ankle_at(m, k, f, k.duration()) - stand).norm(), 1e-9);
    const double swing_end = shape.wind_up_s + shape.swing_s;
    EXPECT_NEAR(ankle_at(m, k, f, shape.wind_up_s).x(), -shape.back_m, 1e-9);
    EXPECT_NEAR(ankle_at(m, k, f, swing_end).x(), shape.reach_m, 1e-9);
  }
}

TEST(KickMotion, StrengthScalesTheSwingDuration) {
  const RobotModel m = RobotModel::load(kKicker);
  const LegGeometry g = LegGeometry::from_model(m, 'r');
  const KickMotion full = KickMotion::make(m, g, Foot::right, 0.23, 1.0);
  const KickMotion half = KickMotion::make(m, g, Foot::right, 0.23, 0.5);
  EXPECT_NEAR(half.duration() - full.duration(), KickShape{}.swing_s, 1e-9);
}

}  // namespace
}  // namespace spotkick::robot
