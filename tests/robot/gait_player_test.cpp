#include "robot/gait_player.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "tests/support/source_paths.hpp"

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

// A point of FOOT's sole in the world, X metres ahead of the ankle along the foot (toe > 0,
// heel < 0): a sole that slides or twists moves its toe and heel.
Eigen::Vector3d sole_point(const RobotModel& m, const GaitPlayer& g, const char* foot, double x) {
  const auto poses = forward_kinematics(m, g.joint_angles(), g.world_from_root());
  return poses[m.link_index(foot)] * Eigen::Vector3d(x, 0, -0.035);
}

TEST(GaitPlayer, StanceFootStaysWhereItTouchedDown) {
  const RobotModel m = RobotModel::load(kKicker);
  GaitParams p;
  GaitPlayer g(m, p, Pose2{}, Rng(3));
  MotionRequest walk;
  walk.kind = MotionRequest::Kind::walk;
  walk.walk = {0.15, 0.02, 0.2};
  const double dt = 0.002;
  const char* names[2] = {"l_foot", "r_foot"};
  const Foot feet[2] = {Foot::left, Foot::right};
  // A foot is in stance unless it is the swing foot of a step in progress. From its
  // touchdown (the first sample in stance) to its liftoff its toe and heel must not move in
  // the world: the body walks 0.3 mm per sample, so a sole carried along with it, sliding
  // or twisting, moves far more than 1e-9 m over a stance (measured drift ~4e-16 m).
  Eigen::Vector3d touchdown[2][2];
  bool in_stance[2] = {false, false};
  double worst = 0.0, worst_z = 0.0;
  int stances = 0, samples = 0;
  for (int i = 0; i < 3000; ++i) {
    g.step(dt, walk, HeadRequest{});
    for (int f = 0; f < 2; ++f) {
      const bool stance = !(g.stepping() && g.swing_foot() == feet[f]);
      const Eigen::Vector3d pts[2] = {sole_point(m, g, names[f], 0.05),
                                      sole_point(m, g, names[f], -0.05)};
      if (stance && !in_stance[f]) {
        touchdown[f][0] = pts[0];
        touchdown[f][1] = pts[1];
        ++stances;
      }
      if (stance) {
        for (int k = 0; k < 2; ++k) {
          worst = std::max(worst, (pts[k] - touchdown[f][k]).norm());
          worst_z = std::max(worst_z, std::abs(pts[k].z()));
        }
        ++samples;
      }
      in_stance[f] = stance;
    }
  }
  EXPECT_GE(stances, 22);  // both feet at the start, then one touchdown per 0.28 s step
  EXPECT_GT(samples, 3000);
  std::cout << "[gait] stance foot drift since touchdown " << worst << " m, height " << worst_z
            << " m over " << stances << " stances\n";
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_z, 1e-9);  // and flat on the ground
}

TEST(GaitPlayer, TwoMetreWalkOdometryIsTheCommandedMotionAndTheBodyFollowsIt) {
  const RobotModel m = RobotModel::load(kKicker);
  GaitParams p;
  GaitPlayer g(m, p, Pose2{}, Rng(11));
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
  ASSERT_FALSE(g.stepping());
  // Odometry is the commanded motion: the speed ramps at accel_mps2 up to 0.2 m/s and back
  // down to 0, and the ramp lost at the start (v^2 / 2a) is the ramp gained at the stop, so
  // the distance is 0.2 m/s times the time the walk was requested (discretisation: +-0.2 mm).
  const double walked_s = steps * dt;
  EXPECT_NEAR(g.odometry().x, p.max_vx_mps * walked_s, 1e-3);
  EXPECT_NEAR(g.odometry().y, 0.0, 1e-12);
  EXPECT_NEAR(g.odometry().yaw, 0.0, 1e-12);
  // and that time is the 2 m at 0.2 m/s plus half the 0.5 s ramp (the loop ends on odometry).
  EXPECT_NEAR(walked_s, 2.0 / 0.2 + 0.5 * 0.2 / p.accel_mps2, 0.01);
  // The real pose differs by the seeded slip only (SlipScalesEachStepAsDocumented checks
  // its size; with seed 11 the distance slips cancel and the yaw slips bend the path).
  EXPECT_NEAR(g.pose().x, g.odometry().x, 0.2);
  EXPECT_LT(std::abs(g.pose().y), 0.2);
  // The body is where its feet are: standing, the soles (forward kinematics) sit either
  // side of the real pose, as they did at the start.
  const Eigen::Vector3d mid = 0.5 * (sole(m, g, "l_foot") + sole(m, g, "r_foot"));
  EXPECT_NEAR(mid.x(), g.pose().x, 1e-4);
  EXPECT_NEAR(mid.y(), g.pose().y, 1e-4);
}

// The slip model (gait_player.hpp): each step's real displacement is its commanded
// (odometry) displacement times 1 + slip_sigma * N(0, 1), and its heading slips by
// effort * slip_yaw_sigma_rad * N(0, 1) over a full step, effort being how hard the step is
// driven (1 at full forward speed). Measured per step over 20 seeds from the outside: the
// real pose's chord over a step against the odometry's.
TEST(GaitPlayer, SlipScalesEachStepAsDocumented) {
  const RobotModel m = RobotModel::load(kKicker);
  const GaitParams p;
  const double dt = 0.002;
  MotionRequest walk;
  walk.kind = MotionRequest::Kind::walk;
  walk.walk.vx_mps = p.max_vx_mps;
  std::vector<double> scale, yaw_z;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    GaitPlayer g(m, p, Pose2{}, Rng::split(seed, "slip_test"));
    Pose2 pose0 = g.pose(), odo0 = g.odometry();
    double effort = 0.0;
    int samples = 0;
    bool was_stepping = false;
    for (int i = 0; i < 2000; ++i) {
      g.step(dt, i < 1500 ? walk : MotionRequest{}, HeadRequest{});
      if (g.stepping() && !was_stepping) {
        effort = std::min(1.0, std::abs(g.velocity().x()) / p.max_vx_mps);
        samples = 0;
      }
      if (g.stepping()) ++samples;
      const bool step_ended = was_stepping && !g.stepping();
      was_stepping = g.stepping();
      if (!step_ended) {
        if (!g.stepping()) {  // standing: the next step starts from here
          pose0 = g.pose();
          odo0 = g.odometry();
        }
        continue;
      }
      const double odo = std::hypot(g.odometry().x - odo0.x, g.odometry().y - odo0.y);
      const double real = std::hypot(g.pose().x - pose0.x, g.pose().y - pose0.y);
      if (odo > 0.01) scale.push_back(real / odo);
      const double yaw_slip =
          std::remainder(g.pose().yaw - pose0.yaw, 2 * M_PI) - (g.odometry().yaw - odo0.yaw);
      if (effort > 0.5)
        yaw_z.push_back(yaw_slip /
                        (effort * p.slip_yaw_sigma_rad * samples * dt / p.step_period_s));
      pose0 = g.pose();
      odo0 = g.odometry();
    }
  }
  const auto mean_sd = [](const std::vector<double>& x) {
    double mean = 0, var = 0;
    for (double v : x) mean += v / x.size();
    for (double v : x) var += (v - mean) * (v - mean) / (x.size() - 1);
    return std::pair<double, double>{mean, std::sqrt(var)};
  };
  const auto [s_mean, s_sd] = mean_sd(scale);
  const auto [z_mean, z_sd] = mean_sd(yaw_z);
  std::cout << "[gait] slip over " << scale.size() << " steps: scale mean " << s_mean << ", sd "
            << s_sd << "; " << yaw_z.size() << " yaw slips / expected sd: mean " << z_mean
            << ", sd " << z_sd << "\n";
  ASSERT_GT(scale.size(), 150u);
  ASSERT_GT(yaw_z.size(), 150u);
  // Measured: 240 steps, scale mean 0.9968, sd 0.0557; 220 yaw slips, z mean -0.056, sd 1.03.
  // The bounds are 4-5 standard errors of each estimate (se of the sd: sd / sqrt(2 n)).
  EXPECT_NEAR(s_mean, 1.0, 0.015);
  EXPECT_NEAR(s_sd, p.slip_sigma, 0.25 * p.slip_sigma);
  EXPECT_NEAR(z_mean, 0.0, 0.3);
  EXPECT_NEAR(z_sd, 1.0, 0.25);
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

// The sole positions of a standing robot in its own frame (feet home).
std::array<Eigen::Vector2d, 2> soles_in_robot(const RobotModel& m, const GaitPlayer& g) {
  const Eigen::Isometry3d robot_from_world = g.pose().to_isometry().inverse();
  return {(robot_from_world * sole(m, g, "l_foot")).head<2>(),
          (robot_from_world * sole(m, g, "r_foot")).head<2>()};
}

TEST(GaitPlayer, KickRunsOnlyFromStandingAndCompletes) {
  const RobotModel m = RobotModel::load(kKicker);
  const double dt = 0.002;
  MotionRequest kick;
  kick.kind = MotionRequest::Kind::kick;
  {  // From standing it starts at once and lasts the file's 0.95 s.
    GaitPlayer g(m, GaitParams{}, Pose2{}, Rng(1));
    g.step(dt, kick, HeadRequest{});
    EXPECT_TRUE(g.kicking());
    int n = 0;
    while (g.kicking() && n < 5000) {
      g.step(dt, MotionRequest{}, HeadRequest{});
      ++n;
    }
    EXPECT_EQ(g.kicks_done(), 1);
    EXPECT_NEAR(n * dt, 0.95, 0.01);
  }
  // Asked while walking, it waits until the robot has stopped, finished its step and
  // brought its feet home, then starts.
  GaitPlayer g(m, GaitParams{}, Pose2{}, Rng(1));
  const auto home = soles_in_robot(m, g);
  MotionRequest walk;
  walk.kind = MotionRequest::Kind::walk;
  walk.walk = {0.2, 0.03, 0.3};
  for (int i = 0; i < 400; ++i) g.step(dt, walk, HeadRequest{});
  ASSERT_TRUE(g.stepping());
  ASSERT_GT(g.velocity().x(), 0.19);
  int waited = 0;
  bool was_stepping = true;
  std::array<Eigen::Vector2d, 2> before = soles_in_robot(m, g);
  while (!g.kicking() && waited < 2000) {
    was_stepping = g.stepping();
    before = soles_in_robot(m, g);
    g.step(dt, kick, HeadRequest{});
    ++waited;
  }
  ASSERT_TRUE(g.kicking());
  EXPECT_EQ(g.kicks_done(), 0);
  // Stopping from 0.2 m/s takes 0.5 s; the kick cannot start earlier.
  EXPECT_GE(waited * dt, 0.2 / GaitParams{}.accel_mps2);
  EXPECT_FALSE(was_stepping);
  EXPECT_EQ(g.velocity().norm(), 0.0);
  for (int f = 0; f < 2; ++f) EXPECT_LT((before[f] - home[f]).norm(), 1e-4) << f;
  int n = 0;
  while (g.kicking() && n < 5000) {
    g.step(dt, MotionRequest{}, HeadRequest{});
    ++n;
  }
  EXPECT_EQ(g.kicks_done(), 1);
  EXPECT_NEAR(n * dt, 0.95, 0.01);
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
    for (int j : mo.joints)
      p.worst_rad = std::max(p.worst_rad, std::abs(q[j] - g.joint_angles()[j]));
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

namespace spotkick::robot {
namespace {

// Walks at full speed until the first fall (at most N_STEPS_MAX steps) and returns how many
// steps started before it (-1: none).
int steps_until_fall(const RobotModel& m, const GaitParams& p, std::uint64_t seed, int max_steps) {
  GaitPlayer g(m, p, Pose2{}, Rng(1));
  g.set_fall_rng(Rng::split(seed, "falls"));
  MotionRequest walk;
  walk.kind = MotionRequest::Kind::walk;
  walk.walk = {p.max_vx_mps, 0.0, 0.0};
  int steps = 0;
  bool was_stepping = false;
  for (int i = 0; i < max_steps * 200 && steps < max_steps; ++i) {
    g.step(0.002, walk, HeadRequest{});
    if (g.fallen()) return steps;
    if (g.stepping() && !was_stepping) ++steps;
    was_stepping = g.stepping();
  }
  return -1;
}

// The per-step probability at full speed is fall_per_step + fall_per_step_speed: the number
// of steps before the first fall is geometric, its mean (1 - p) / p.
TEST(GaitPlayer, FallsPerStepAtTheProfilesRate) {
  const RobotModel m = RobotModel::load(kKicker);
  GaitParams p;
  p.fall_per_step = 0.01;
  p.fall_per_step_speed = 0.03;  // full speed: 0.04 per step
  double sum = 0;
  const int n = 150;
  for (int seed = 1; seed <= n; ++seed) {
    const int k = steps_until_fall(m, p, seed, 2000);
    ASSERT_GE(k, 0) << seed;
    sum += k;
  }
  const double q = 0.04, mean = sum / n, expected = (1 - q) / q;
  const double se = std::sqrt(1 - q) / q / std::sqrt(n);  // sd of a geometric / sqrt(n)
  std::cout << "[gait_player] steps before a fall: mean " << mean << " (expected " << expected
            << ")\n";
  EXPECT_NEAR(mean, expected, 4 * se);
  // Without the probabilities nothing falls in 300 steps.
  EXPECT_EQ(steps_until_fall(m, GaitParams{}, 1, 300), -1);
}

// A fall tips the body over about its toes, it lies fall_lie_s, gets up through the get_up
// file in its duration and stands where it fell, feet home, with one fall counted; requests
// meanwhile are ignored.
TEST(GaitPlayer, AFallTipsOverLiesGetsUpAndStandsWhereItFell) {
  const RobotModel m = RobotModel::load(kKicker);
  const MotionLibrary lib =
      MotionLibrary::load(std::string(SPOTKICK_SOURCE_DIR) + "/assets/motions", m);
  GaitParams p;
  p.fall_per_step = 1.0;  // the first step is a fall
  p.fall_lie_s = 0.5;
  GaitPlayer g(m, p, Pose2{1.0, 0.5, 0.3}, Rng(1), &lib);
  MotionRequest walk;
  walk.kind = MotionRequest::Kind::walk;
  walk.walk = {0.2, 0.0, 0.0};
  const double dt = 0.002, get_up = lib.get("get_up").duration_s();
  double t = 0, lowest_head = 1e9, down_s = 0;
  Pose2 at_fall;
  while (t < 10.0) {
    g.step(dt, walk, HeadRequest{});
    t += dt;
    if (g.fallen()) {
      if (down_s == 0) at_fall = g.pose();
      down_s += dt;
      const auto poses = forward_kinematics(m, g.joint_angles(), g.world_from_root());
      lowest_head = std::min(lowest_head, poses[m.link_index("head")].translation().z());
      walk.walk = {0.2, 0.05, 0.5};  // ignored while down
    } else if (down_s > 0) {
      break;
    }
  }
  EXPECT_EQ(g.falls(), 1);
  // Down for the fall (0.6 s), the lie and the get-up motion, to a step.
  EXPECT_NEAR(down_s, 0.6 + p.fall_lie_s + get_up, 2 * dt);
  EXPECT_LT(lowest_head, 0.2);  // the head (0.43 m up standing) came down near the carpet
  EXPECT_EQ(g.fall_tilt_rad(), 0.0);
  EXPECT_NEAR(g.pose().x, at_fall.x, 1e-12);  // where it fell: the tilt moved no feet
  EXPECT_NEAR(g.pose().yaw, at_fall.yaw, 1e-12);
  EXPECT_NEAR(sole(m, g, "l_foot").z(), 0.0, 1e-6);  // standing on both soles again
  EXPECT_NEAR(sole(m, g, "r_foot").z(), 0.0, 1e-6);
}

}  // namespace
}  // namespace spotkick::robot
