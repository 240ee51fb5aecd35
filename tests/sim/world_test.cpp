#include "sim/world.hpp"

#include <gtest/gtest.h>

#include "robot/kinematics.hpp"
#include "sim/keeper_agent.hpp"

namespace spotkick::sim {
namespace {

struct Fixture {
  Scenario scenario = parse_scenario("keeper: {script: static}\n", "t.yaml", ".");
  robot::RobotModel kicker =
      robot::RobotModel::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/robot/kicker.urdf");
  std::vector<Eigen::Isometry3d> far_away() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(-3.0, 0.0, 0.25);
    return robot::forward_kinematics(kicker, robot::JointAngles(kicker.joints().size(), 0.0), t);
  }
};

TEST(World, BallRestsOnItsSpot) {
  Fixture f;
  World w(f.scenario, f.kicker, f.far_away(), KeeperAgent(f.scenario, Rng(1)).pose());
  for (int i = 0; i < 500; ++i) w.step(0.002);
  const BallState b = w.ball();
  EXPECT_NEAR(b.position.x(), 3.0, 1e-3);
  EXPECT_NEAR(b.position.z(), f.scenario.ball.radius_m, 2e-3);
  EXPECT_LT(b.velocity.norm(), 1e-3);
}

TEST(World, RollingBallSlowsDownAndStops) {
  Fixture f;
  World w(f.scenario, f.kicker, f.far_away(), KeeperAgent(f.scenario, Rng(1)).pose());
  const double r = f.scenario.ball.radius_m;
  w.set_ball({0.0, 0.0, r}, {1.0, 0.0, 0.0}, {0.0, 1.0 / r, 0.0});  // rolling without slip
  double x_prev = 0.0;
  for (int i = 0; i < 10000; ++i) {
    w.step(0.002);
    ASSERT_GE(w.ball().position.x(), x_prev - 1e-6);
    x_prev = w.ball().position.x();
  }
  EXPECT_LT(w.ball().velocity.norm(), 0.02);
  EXPECT_GT(x_prev, 0.2);  // it rolled, and stopped within the 20 s
}

TEST(World, BallShotAtTheKeeperBouncesBackAndReportsTheTouch) {
  Fixture f;
  World w(f.scenario, f.kicker, f.far_away(), KeeperAgent(f.scenario, Rng(1)).pose());
  w.set_ball({3.8, 0.0, 0.2}, {4.0, 0.0, 0.0});
  bool touched = false;
  for (int i = 0; i < 300; ++i) {
    w.step(0.002);
    touched = touched || w.ball_touched_keeper();
  }
  EXPECT_TRUE(touched);
  EXPECT_LT(w.ball().velocity.x(), 0.0);
  EXPECT_LT(w.ball().position.x(), 4.5);
}

TEST(World, MovingKinematicFootPushesTheBall) {
  Fixture f;
  const int foot = f.kicker.link_index("r_foot");
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(2.75, 0.045, 0.23);
  const robot::JointAngles q(f.kicker.joints().size(), 0.0);
  std::vector<Eigen::Isometry3d> links = robot::forward_kinematics(f.kicker, q, base);
  World w(f.scenario, f.kicker, links, KeeperAgent(f.scenario, Rng(1)).pose());
  // Slide the whole robot forward at 2 m/s through the ball on the spot.
  for (int i = 0; i < 100; ++i) {
    base.translation().x() += 2.0 * 0.002;
    links = robot::forward_kinematics(f.kicker, q, base);
    w.set_kicker_links(links);
    w.step(0.002);
  }
  (void)foot;
  EXPECT_GT(w.ball().velocity.x(), 1.0);
}

}  // namespace
}  // namespace spotkick::sim
