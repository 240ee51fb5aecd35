#include "robot/gait_player.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace spotkick::robot {
namespace {

const std::string kKicker = std::string(SPOTKICK_SOURCE_DIR) + "/assets/robot/kicker.urdf";

Eigen::Vector3d sole(const RobotModel& m, const GaitPlayer& g, const char* foot) {
  const auto poses = forward_kinematics(m, g.joint_angles(), g.world_from_root());
  return poses[m.link_index(foot)].translation() - Eigen::Vector3d(0, 0, 0.035);
}

TEST(GaitPlayer, StandingPutsBothSolesOnTheGround) {
  const RobotModel m = RobotModel::load(kKicker);
  GaitPlayer g(m, GaitParams{}, Pose2{1.0, 2.0, 0.5}, Rng(1));
  g.step(0.002, MotionRequest{}, HeadRequest{});
  EXPECT_NEAR(sole(m, g, "l_foot").z(), 0.0, 1e-9);
  EXPECT_NEAR(sole(m, g, "r_foot").z(), 0.0, 1e-9);
}

TEST(GaitPlayer, StanceFootDriftsLessThan1mmPerStep) {
  const RobotModel m = RobotModel::load(kKicker);
  GaitParams p;
  GaitPlayer g(m, p, Pose2{}, Rng(3));
  MotionRequest walk;
  walk.kind = MotionRequest::Kind::walk;
  walk.walk = {0.15, 0.02, 0.2};
  const double dt = 0.002;
  // Track each foot while it is on the ground (sole height ~0) and not the swing foot.
  Eigen::Vector3d last[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  bool was_down[2] = {false, false};
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    g.step(dt, walk, HeadRequest{});
    const Eigen::Vector3d s[2] = {sole(m, g, "l_foot"), sole(m, g, "r_foot")};
    for (int f = 0; f < 2; ++f) {
      const bool down = std::abs(s[f].z()) < 1e-9;
      if (down && was_down[f]) worst = std::max(worst, (s[f] - last[f]).norm());
      last[f] = s[f];
      was_down[f] = down;
    }
  }
  // A foot on the ground moves only at the instant of touchdown/liftoff (zero-height
  // samples at the swing ends); per sample that is far below 1 mm.
  EXPECT_LT(worst, 1e-3);
}

TEST(GaitPlayer, TwoMetreWalkEndsWithin10PercentByOdometryAndTruth) {
  const RobotModel m = RobotModel::load(kKicker);
  GaitPlayer g(m, GaitParams{}, Pose2{}, Rng(11));
  MotionRequest walk;
  walk.kind = MotionRequest::Kind::walk;
  walk.walk.vx_mps = 0.2;
  const double dt = 0.002;
  int steps = 0;
  while (g.odometry().x < 2.0 && steps < 100000) {
    g.step(dt, walk, HeadRequest{});
    ++steps;
  }
  for (int i = 0; i < 1000; ++i) g.step(dt, MotionRequest{}, HeadRequest{});
  EXPECT_NEAR(g.odometry().x, 2.0, 0.2);
  EXPECT_NEAR(g.pose().x, 2.0, 0.2);
  EXPECT_LT(std::abs(g.pose().y), 0.2);
}

TEST(GaitPlayer, SameSeedSamePathDifferentSeedDifferentSlip) {
  const RobotModel m = RobotModel::load(kKicker);
  MotionRequest walk;
  walk.kind = MotionRequest::Kind::walk;
  walk.walk.vx_mps = 0.2;
  const auto run = [&](std::uint64_t seed) {
    GaitPlayer g(m, GaitParams{}, Pose2{}, Rng(seed));
    for (int i = 0; i < 2000; ++i) g.step(0.002, walk, HeadRequest{});
    return g.pose();
  };
  EXPECT_EQ(run(5).x, run(5).x);
  EXPECT_NE(run(5).x, run(6).x);
}

TEST(GaitPlayer, KickRunsOnlyFromStandingAndCompletes) {
  const RobotModel m = RobotModel::load(kKicker);
  GaitPlayer g(m, GaitParams{}, Pose2{}, Rng(1));
  MotionRequest kick;
  kick.kind = MotionRequest::Kind::kick;
  g.step(0.002, kick, HeadRequest{});
  EXPECT_TRUE(g.kicking());
  int n = 0;
  while (g.kicking() && n < 5000) {
    g.step(0.002, MotionRequest{}, HeadRequest{});
    ++n;
  }
  EXPECT_EQ(g.kicks_done(), 1);
  EXPECT_NEAR(n * 0.002, 0.95, 0.01);
}

}  // namespace
}  // namespace spotkick::robot

namespace spotkick::robot {
namespace {

struct Playback {
  double seconds = 0.0;    ///< how long the motion played
  double worst_rad = 0.0;  ///< largest joint difference from the file's sample
};

// Steps G standing until its playing motion MO (keys stretched by STRETCH) ends, comparing
// every driven joint with the file's sample each step.
Playback play_out(GaitPlayer& g, const Motion& mo, double stretch) {
  const auto playing = [&] { return g.kicking() || g.diving(); };
  Playback p;
  while (playing()) {
    g.step(0.002, MotionRequest{}, HeadRequest{});
    p.seconds += 0.002;
    if (!playing()) break;
    JointAngles q = g.joint_angles();
    mo.sample(p.seconds, stretch, q);
    for (int j : mo.joints) p.worst_rad = std::max(p.worst_rad, std::abs(q[j] - g.joint_angles()[j]));
  }
  return p;
}

TEST(GaitPlayer, KicksPlayTheKickMotionFileStretchedByStrength) {
  const RobotModel m = RobotModel::load(kKicker);
  const MotionLibrary lib =
      MotionLibrary::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/motions", m);
  for (double strength : {1.0, 0.5}) {
    GaitPlayer g(m, GaitParams{}, Pose2{}, Rng(1), &lib);
    MotionRequest kick;
    kick.kind = MotionRequest::Kind::kick;
    kick.kick = {Foot::left, strength};
    g.step(0.002, kick, HeadRequest{});
    const Motion& mo = lib.kick(Foot::left);
    const Playback p = play_out(g, mo, 1.0 / strength);
    EXPECT_LT(p.worst_rad, 1e-9);
    EXPECT_NEAR(p.seconds, mo.duration_s(1.0 / strength), 0.003);
  }
}

TEST(GaitPlayer, RejectsMotionsSolvedForAnotherPelvisHeight) {
  const RobotModel m = RobotModel::load(kKicker);
  GaitParams p;
  p.hip_height_m = 0.21;
  EXPECT_THROW(GaitPlayer(m, p, Pose2{}, Rng(1)), InputError);
}

TEST(GaitPlayer, ADiveStartsMidStepPlaysItsFileAndEndsStandingWithTheFeetHome) {
  const RobotModel m = RobotModel::load(kKicker);
  const MotionLibrary lib =
      MotionLibrary::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/motions", m);
  GaitPlayer g(m, GaitParams{}, Pose2{}, Rng(1), &lib);
  MotionRequest walk;
  walk.kind = MotionRequest::Kind::walk;
  walk.walk.vy_mps = 0.08;
  for (int i = 0; i < 100; ++i) g.step(0.002, walk, HeadRequest{});
  ASSERT_TRUE(g.stepping());  // mid-step: a kick would wait, a dive does not
  MotionRequest dive;
  dive.kind = MotionRequest::Kind::dive;
  dive.dive.side = Foot::right;
  const Pose2 before = g.pose();
  g.step(0.002, dive, HeadRequest{});
  EXPECT_TRUE(g.diving());
  EXPECT_FALSE(g.kicking());
  EXPECT_FALSE(g.stepping());
  const Motion& mo = lib.get("dive_right");
  const Playback p = play_out(g, mo, 1.0);
  EXPECT_LT(p.worst_rad, 1e-9);
  EXPECT_NEAR(p.seconds, mo.duration_s(1.0), 0.003);
  EXPECT_EQ(g.dives_done(), 1);
  EXPECT_EQ(g.kicks_done(), 0);
  EXPECT_EQ(g.pose().y, before.y);  // the base motion of a fall is the caller's
  // Standing again with both soles on the ground under the robot: no step left to finish.
  g.step(0.002, MotionRequest{}, HeadRequest{});
  EXPECT_FALSE(g.stepping());
  EXPECT_NEAR(sole(m, g, "l_foot").z(), 0.0, 1e-9);
  EXPECT_NEAR(sole(m, g, "r_foot").z(), 0.0, 1e-9);
}

}  // namespace
}  // namespace spotkick::robot
