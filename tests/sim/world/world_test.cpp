#include "sim/world/world.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <cmath>

#include "robot/figure_bounds.hpp"
#include "robot/kinematics.hpp"
#include "sim/episode/keeper_agent.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::sim {
namespace {

struct Fixture {
  explicit Fixture(const std::string& yaml = "keeper: {script: static}\n")
      : scenario(parse_scenario(yaml, "t.yaml", ".")) {}
  Scenario scenario;
  robot::RobotModel kicker =
      robot::RobotModel::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/robot/kicker.urdf");
  robot::MotionLibrary motions = robot::MotionLibrary::generated(kicker);
  std::vector<Eigen::Isometry3d> keeper_links() const {
    return KeeperAgent(scenario, kicker, motions, Rng(1)).links();
  }
  std::vector<Eigen::Isometry3d> far_away() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(-3.0, 0.0, 0.25);
    return robot::forward_kinematics(kicker, robot::JointAngles(kicker.joints().size(), 0.0), t);
  }
};

TEST(World, BallRestsOnItsSpot) {
  Fixture f;
  World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, f.far_away(),
          f.keeper_links());
  for (int i = 0; i < 500; ++i) w.step(0.002);
  const BallState b = w.ball();
  EXPECT_NEAR(b.position.x(), 3.0, 1e-3);
  EXPECT_NEAR(b.position.z(), f.scenario.ball.radius_m, 2e-3);
  EXPECT_LT(b.velocity.norm(), 1e-3);
}

TEST(World, RollingBallSlowsDownAndStops) {
  Fixture f;
  World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, f.far_away(),
          f.keeper_links());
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
  World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, f.far_away(),
          f.keeper_links());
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

// A keeper that has dived lies on the ground (robot/side_rest.hpp): a ball rolled along the
// ground at any of 9 points of it from its feet to its hands stops there, none passes under it.
// (The first version's dive pose, an arm held out sideways, propped the body 14 cm off the
// ground on its hand, and balls rolled under the torso into the goal.)
TEST(World, ABallRolledAtALyingKeeperDoesNotPassUnderIt) {
  Fixture f("keeper: {script: dive, reaction_delay_s: 0.0, dive_speed_mps: 1.5}\n");
  KeeperAgent k(f.scenario, f.kicker, f.motions, Rng(1));
  Eigen::Vector3d p(3.0, 0.0, 0.07);
  const Eigen::Vector3d v(3.0, -1.2, 0.0);  // crosses the line at y = -0.6
  for (int i = 0; i < 1500; ++i) {
    if (i >= 100) p += v * 0.002;
    k.step(i * 0.002, 0.002, p, i >= 100 ? v : Eigen::Vector3d::Zero());
  }
  ASSERT_TRUE(k.lying());
  // It rolled over toward -y: from its feet (now the inner end) to its hands (the outer);
  // balls whose whole width meets the body (a ball off an end glances past it).
  const Eigen::AlignedBox3d body = robot::visual_bounds(f.kicker, k.links());
  const double r = f.scenario.ball.radius_m;
  const double inner = body.max().y() - r, outer = body.min().y() + r;
  ASSERT_GT(inner - outer, 0.35);
  const double goal_x = f.scenario.goal_line_x();
  int stopped = 0;
  for (int n = 0; n < 9; ++n) {
    const double ball_y = inner + (outer - inner) * n / 8.0;
    World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, f.far_away(), k.links());
    w.set_ball({goal_x - 0.7, ball_y, r}, {2.5, 0.0, 0.0});
    bool touched = false;
    for (int i = 0; i < 500; ++i) {
      w.step(0.002);
      touched = touched || w.ball_touched_keeper();
    }
    EXPECT_TRUE(touched) << ball_y;
    EXPECT_LT(w.ball().position.x(), goal_x) << "under the lying keeper at " << ball_y << " m";
    stopped += w.ball().position.x() < goal_x;
  }
  EXPECT_EQ(stopped, 9);
}

TEST(World, MovingKinematicFootPushesTheBall) {
  Fixture f;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(2.75, 0.045, 0.23);
  const robot::JointAngles q(f.kicker.joints().size(), 0.0);
  std::vector<Eigen::Isometry3d> links = robot::forward_kinematics(f.kicker, q, base);
  World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, links, f.keeper_links());
  // Slide the whole robot forward at 2 m/s through the ball on the spot.
  for (int i = 0; i < 100; ++i) {
    base.translation().x() += 2.0 * 0.002;
    links = robot::forward_kinematics(f.kicker, q, base);
    w.set_kicker_links(links);
    w.step(0.002);
  }
  EXPECT_GT(w.ball().velocity.x(), 1.0);
}

// --- Rolling resistance against the closed form -------------------------------------------
//
// What Bullet 3.24 does (btSequentialImpulseConstraintSolver.cpp, btManifoldResult.cpp):
//  * The contact's rolling coefficient is combined as
//      mu_r = ball.rolling * ground.friction + ground.rolling * ball.friction
//    (btManifoldResult::calculateCombinedRollingFriction). The ground has friction 1 and
//    rolling friction 0, so mu_r = BallDef::rolling_friction (a length, in m).
//  * convertContact adds, for one point per manifold, three angular-only rows
//    (addTorsionalFrictionConstraint): about the normal with the spinning coefficient and
//    about the two tangent axes (btPlaneSpace1 of the normal: y and x for a flat ground)
//    with mu_r. Each row drives the relative angular velocity about its axis to zero; its
//    impulse is clamped to +- min(mu_r * P_n, mu_r), where P_n is the contact's normal
//    impulse of this step (the min() is a cap that only bites for P_n > 1 N s; here
//    P_n = m g dt ~ 4e-3 N s).
//  So the rolling friction is a resistance torque of at most tau = mu_r N = mu_r m g about
//  the axis of rolling, and the ordinary (Coulomb) friction row at the contact keeps the ball
//  from slipping.
//
// Rolling without slip (v = w r) on flat ground, with F the tangential contact force
// (positive backwards) and I = 2/5 m r^2 (a solid btSphereShape):
//    m dv/dt = -F
//    I dw/dt =  F r - mu_r m g
//  Substituting dw/dt = (dv/dt) / r and eliminating F:
//    (I / r + m r) dv/dt = -mu_r m g   =>   a = -dv/dt = mu_r g r / (r^2 + I/m)
//                                          = (5/7) mu_r g / r           (constant)
//  so the ball stops after d = v0^2 / (2 a) = 7 r v0^2 / (10 mu_r g), in t = v0 / a.
//  The needed F / N = (5/7) mu_r / r ~ 0.06 is far below the Coulomb limit (0.5), so it
//  indeed does not slip. With the defaults (r 0.07 m, mu_r 0.0057 m): a = 0.570 m/s^2.
double closed_form_roll_distance(const Scenario& s, double v0) {
  constexpr double kGroundFriction = 1.0, kGroundRolling = 0.0, kG = 9.81;  // as world.cpp
  const double mu_r = s.ball.rolling_friction * kGroundFriction + kGroundRolling * s.ball.friction;
  const double a = (5.0 / 7.0) * mu_r * kG / s.ball.radius_m;
  return v0 * v0 / (2.0 * a);
}

// Rolls the ball without slip along +x at V0 from (x0, 2.0) until it stops (horizontal speed
// under 1 mm/s); the distance. (Once its spin is gone Bullet leaves a creep of ~0.3 mm/s that
// neither friction row removes; it is far below the referee's 3 cm/s "stopped".)
double measured_roll_distance(const Fixture& f, double v0, double* seconds = nullptr) {
  World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, f.far_away(),
          f.keeper_links());
  const double r = f.scenario.ball.radius_m, x0 = -2.0, dt = 0.002;
  w.set_ball({x0, 2.0, r}, {v0, 0.0, 0.0}, {0.0, v0 / r, 0.0});
  int i = 0;
  for (; i < 60 * 500; ++i) {
    w.step(dt);
    if (i > 10 && w.ball().velocity.head<2>().norm() < 1e-3) break;
  }
  if (seconds) *seconds = i * dt;
  return w.ball().position.x() - x0;
}

TEST(World, RollDistanceMatchesTheRollingResistanceClosedForm) {
  Fixture f;
  for (double v0 : {0.5, 1.0}) {
    double t = 0.0;
    const double d = measured_roll_distance(f, v0, &t);
    const double expected = closed_form_roll_distance(f.scenario, v0);
    EXPECT_NEAR(d, expected, 0.10 * expected) << "v0 " << v0 << " m/s, stopped after " << t << " s";
  }
}

// Rolling resistance has no preferred direction: a ball rolled at any heading keeps it and
// stops as far away as along x. (Bullet's own rolling friction failed this: it clamps the
// resistance per ground axis, so a 20 degree roll ended at 9 degrees.)
TEST(World, TheBallRollsStraightAtAnyHeading) {
  Fixture f;
  const double r = f.scenario.ball.radius_m, v0 = 2.0;
  const double along_x = measured_roll_distance(f, v0);
  for (double deg : {10.0, 20.0, 45.0, 70.0, 160.0}) {
    World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, f.far_away(),
            f.keeper_links());
    const double h = deg * M_PI / 180.0;
    const Eigen::Vector3d p0(-2.0, 0.0, r), dir(std::cos(h), std::sin(h), 0.0);
    // Rolling without slip: w = z x v / r.
    w.set_ball(p0, v0 * dir, Eigen::Vector3d::UnitZ().cross(v0 * dir) / r);
    for (int i = 0; i < 20 * 500; ++i) {
      w.step(0.002);
      if (i > 10 && w.ball().velocity.head<2>().norm() < 1e-3) break;
    }
    const Eigen::Vector2d moved = (w.ball().position - p0).head<2>();
    const double heading = std::atan2(moved.y(), moved.x()) * 180.0 / M_PI;
    EXPECT_NEAR(heading, deg, 0.5) << deg;
    EXPECT_NEAR(moved.norm(), along_x, 0.02 * along_x) << deg;
  }
}

TEST(World, RollDistanceScalesWithTheSquareOfTheSpeed) {
  Fixture f;
  const double d1 = measured_roll_distance(f, 0.6), d2 = measured_roll_distance(f, 1.2);
  EXPECT_NEAR(d2 / d1, 4.0, 0.4);
}

TEST(World, RollDistanceFollowsTheRollingCoefficient) {
  Fixture f("keeper: {script: static}\nball: {rolling_friction: 0.006}\n");
  const double d = measured_roll_distance(f, 1.5);
  const double expected = closed_form_roll_distance(f.scenario, 1.5);
  EXPECT_NEAR(d, expected, 0.10 * expected);
}

// --- Calibration against a real RoboCup ball on artificial grass ---------------------------
// Figures of the Webots RoboCup ball calibration (github.com/cyberbotics/webots pull request
// 2878): started at 0.841 m/s it rolled 0.621 m; dropped from 2 m it bounced to about 0.5 m.

TEST(World, TheDefaultBallRollsAsFarAsTheRealOne) {
  Fixture f;
  const double d = measured_roll_distance(f, 0.841);
  std::printf("0.841 m/s rolled %.3f m (real ball: 0.621 m)\n", d);
  EXPECT_NEAR(d, 0.621, 0.05 * 0.621);
}

TEST(World, TheDefaultBallBouncesAsHighAsTheRealOne) {
  Fixture f;
  World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, f.far_away(),
          f.keeper_links());
  const double r = f.scenario.ball.radius_m;
  w.set_ball({-2.0, 2.0, 2.0 + r}, {0.0, 0.0, 0.0});  // its bottom 2 m above the carpet
  bool fell = false;
  double apex = 0.0;
  for (int i = 0; i < 3 * 500; ++i) {
    w.step(0.002);
    const Eigen::Vector3d v = w.ball().velocity;
    if (!fell && v.z() > 0) fell = true;  // the first bounce
    if (fell) apex = std::max(apex, w.ball().position.z() - r);
    if (fell && v.z() < 0 && apex > 0) break;
  }
  std::printf("dropped from 2 m, bounced to %.3f m (real ball: about 0.5 m)\n", apex);
  EXPECT_NEAR(apex, 0.5, 0.1);
}

// --- Goal frame ---------------------------------------------------------------------------

// Bullet combines restitution as the product (btManifoldResult::calculateCombinedRestitution);
// posts and crossbar have 0.6 (world.cpp).
constexpr double kPostRestitution = 0.6;

TEST(World, BallShotAtAPostBouncesBackOffIt) {
  Fixture f("keeper: {script: none}\n");
  World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, f.far_away(),
          f.keeper_links());
  const double gx = f.scenario.goal_line_x();
  const double post_y = 0.5 * f.scenario.goal.width_m + 0.5 * f.scenario.goal.post_diameter_m;
  const double v_in = 5.0;
  w.set_ball({gx - 0.6, post_y, 0.3}, {v_in, 0.0, 0.0});  // straight at the post's axis
  double max_x = -1e9;
  for (int i = 0; i < 150; ++i) {  // 0.3 s: to the post in 0.1 s, then away
    w.step(0.002);
    max_x = std::max(max_x, w.ball().position.x());
  }
  const BallState b = w.ball();
  const double e = f.scenario.ball.restitution * kPostRestitution;
  EXPECT_LT(b.velocity.x(), -0.1 * v_in);                  // it came back
  EXPECT_LT(b.velocity.head<2>().norm(), e * v_in + 0.5);  // not faster than e allows
  EXPECT_LT(max_x, gx - f.scenario.ball.radius_m + 0.01);  // it never got into the post
  EXPECT_LT(b.position.x(), gx - 0.2);
}

// Shoots the ball from 1 m before the goal line at (0.5 m, HEIGHT) straight into the goal at
// SPEED, with no keeper, for 4 s; the furthest centre x and the final state.
struct NetShot {
  double max_x = -1e9;
  BallState end;
};
NetShot shoot_into_the_net(double speed, double height) {
  Fixture f("keeper: {script: none}\n");
  World w(f.scenario.field, f.scenario.goal, f.scenario.ball, f.kicker, f.far_away(),
          f.keeper_links());
  w.set_ball({f.scenario.goal_line_x() - 1.0, 0.5, height}, {speed, 0.0, 0.0});
  NetShot shot;
  for (int i = 0; i < 2000; ++i) {
    w.step(0.002);
    shot.max_x = std::max(shot.max_x, w.ball().position.x());
  }
  shot.end = w.ball();
  return shot;
}

TEST(World, BallShotIntoTheGoalDoesNotPassTheBackNet) {
  const Scenario s = parse_scenario("keeper: {script: none}\n", "t.yaml", ".");
  const double back = s.goal_line_x() + s.goal.depth_m;  // inner face of the back net
  // Up to 30 m/s (6 cm a step, more than the 2 cm net is thick): CCD must hold the ball.
  for (double v : {3.0, 6.0, 12.0, 20.0, 30.0})
    for (double z : {0.1, 0.4, 0.9}) {
      const NetShot shot = shoot_into_the_net(v, z);
      EXPECT_LT(shot.max_x, back) << v << " m/s at " << z << " m";  // centre stays inside
      // The surface goes at most Bullet's allowed CCD penetration (4 cm) into the net.
      EXPECT_LT(shot.max_x + s.ball.radius_m, back + 0.04) << v << " m/s at " << z << " m";
    }
}

TEST(World, BallShotIntoTheGoalComesToRestInTheNet) {
  const Scenario s = parse_scenario("keeper: {script: none}\n", "t.yaml", ".");
  for (double v : {3.0, 6.0, 20.0})
    for (double z : {0.1, 0.4, 0.9}) {
      const NetShot shot = shoot_into_the_net(v, z);
      // Still wholly over the goal line and at rest after 4 s: the net took the ball's energy.
      EXPECT_GT(shot.end.position.x(), s.goal_line_x() + s.ball.radius_m)
          << v << " m/s at " << z << " m";
      EXPECT_LT(shot.end.velocity.head<2>().norm(), 0.05) << v << " m/s at " << z << " m";
    }
}

}  // namespace
}  // namespace spotkick::sim
