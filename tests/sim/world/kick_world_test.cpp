// The kick in the Bullet world: the robot stands with a resting ball at a foot's kick spot
// (0.15 m ahead of the robot origin, y = -/+0.045 for the right / left foot), the GaitPlayer
// plays the kick motion file, forward kinematics feeds the kinematic link bodies every
// physics step (as sim/episode/episode.cpp does), and contact alone moves the ball. The figures are
// printed for the record; the bounds are what those measurements meet with a margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <optional>

#include "common/rng.hpp"
#include "robot/gait_player.hpp"
#include "robot/kinematics.hpp"
#include "robot/motion_library.hpp"
#include "robot/robot_profile.hpp"
#include "sim/episode/scenario.hpp"
#include "sim/world/world.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::sim {
namespace {

const std::string kSource = SPOTKICK_SOURCE_DIR;

struct KickResult {
  double speed_mps = 0.0;      ///< peak horizontal ball speed within 0.15 s of first contact
  double direction_rad = 0.0;  ///< ball heading minus the kicking foot's heading
  double roll_m = 0.0;         ///< ball travel until it stops (open field) or the time limit
  bool touched = false;
  bool crossed_goal_line = false;    ///< the ball entered the goal (only with a goal ahead)
  std::optional<double> crossing_y;  ///< where the centre crossed the goal line's x
  double drawn_yaw_rad = 0.0;        ///< the kick's drawn body turn
  double drawn_speed_scale = 1.0;    ///< and swing speed factor
};

struct Rig {
  robot::RobotModel model = robot::RobotModel::load(kSource + "/assets/robot/kicker.urdf");
  robot::MotionLibrary motions = robot::MotionLibrary::load(kSource + "/assets/motions", model);
};

// Seeded set-up noise: the ball's offset from the kick spot (robot frame) and the robot's yaw.
struct Jitter {
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  ///< m
  double yaw_rad = 0.0;
};

// Kicks with FOOT a ball resting at BALL_XY, the robot placed so the ball is at the kick spot
// plus the jitter, at RATE_HZ physics; simulates ROLL_S seconds after the kick.
KickResult kick(const Rig& rig, robot::Foot foot, const Eigen::Vector2d& ball_xy,
                const Jitter& jitter, double rate_hz, double roll_s,
                const robot::GaitParams& gait_params = {}, std::uint64_t kick_seed = 1,
                double strength = 1.0) {
  Scenario s = parse_scenario("keeper: {script: none}\n", "kick.yaml", ".");
  s.ball.spot = ball_xy;
  const double side = foot == robot::Foot::right ? -1.0 : 1.0;
  // The ball at (0.15, side * 0.045) + offset in the robot frame.
  const Eigen::Vector2d in_robot = Eigen::Vector2d(0.15, side * 0.045) + jitter.offset;
  const Eigen::Vector2d origin = ball_xy - Eigen::Rotation2Dd(jitter.yaw_rad) * in_robot;
  const robot::Pose2 start{origin.x(), origin.y(), jitter.yaw_rad};
  robot::GaitPlayer gait(rig.model, gait_params, start, Rng::split(1, "gait_slip"), &rig.motions);
  gait.set_kick_rng(Rng::split(kick_seed, "kick_error"));
  std::vector<Eigen::Isometry3d> links =
      robot::forward_kinematics(rig.model, gait.joint_angles(), gait.world_from_root());
  World world(s.field, s.goal, s.ball, rig.model, links, {});
  const double dt = 1.0 / rate_hz;
  for (int i = 0; i < static_cast<int>(0.2 * rate_hz); ++i) world.step(dt);  // ball settles
  robot::MotionRequest request;
  request.kind = robot::MotionRequest::Kind::kick;
  request.kick.foot = foot;
  request.kick.strength = strength;
  KickResult r;
  double first_touch = -1.0, t = 0.0, stopped_for = 0.0;
  const Eigen::Vector3d ball0 = world.ball().position;
  const double end = gait.motions().kick(foot).duration_s() + roll_s;
  for (; t < end; t += dt) {
    gait.step(dt, request, robot::HeadRequest{});
    request.kind = robot::MotionRequest::Kind::stand;
    links = robot::forward_kinematics(rig.model, gait.joint_angles(), gait.world_from_root());
    world.set_kicker_links(links);
    world.step(dt);
    const BallState b = world.ball();
    if (world.ball_touched_kicker() && first_touch < 0) first_touch = t;
    if (first_touch >= 0 && t - first_touch <= 0.15) {
      const double v = b.velocity.head<2>().norm();
      if (v > r.speed_mps) {
        r.speed_mps = v;
        // The kicking foot points along the robot's x axis (hip yaw 0 in the kick).
        r.direction_rad =
            std::remainder(std::atan2(b.velocity.y(), b.velocity.x()) - start.yaw, 2.0 * M_PI);
      }
    }
    if (!r.crossing_y && b.position.x() >= s.goal_line_x()) r.crossing_y = b.position.y();
    if (b.position.x() > s.goal_line_x() + s.ball.radius_m &&
        std::abs(b.position.y()) < 0.5 * s.goal.width_m)
      r.crossed_goal_line = true;
    stopped_for = (first_touch >= 0 && b.velocity.norm() < 0.01) ? stopped_for + dt : 0.0;
    if (stopped_for > 0.2) break;
  }
  r.touched = first_touch >= 0;
  r.drawn_yaw_rad = gait.kick_error().yaw_offset_rad;
  r.drawn_speed_scale = gait.kick_error().speed_scale;
  r.roll_m = (world.ball().position - ball0).head<2>().norm();
  return r;
}

struct Stats {
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0;
};

Stats stats(const std::vector<double>& x) {
  Stats s;
  s.mean = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  for (double v : x) s.sd += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(s.sd / (x.size() - 1));
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  return s;
}

// Least-squares slope of Y on X (0 when X does not vary).
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / x.size();
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / y.size();
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0.0;
}

// Seed N's set-up: ball offset uniform in +-1 cm on both axes, robot yaw in +-5 degrees.
Jitter jitter_of(std::uint64_t seed) {
  Rng rng = Rng::split(seed, "kick_world_test");
  Jitter j;
  j.offset.x() = rng.uniform(-0.01, 0.01);
  j.offset.y() = rng.uniform(-0.01, 0.01);
  j.yaw_rad = rng.uniform(-5.0, 5.0) * M_PI / 180.0;
  return j;
}

constexpr double kDeg = M_PI / 180.0;
constexpr int kSeeds = 20;

TEST(KickWorld, DefaultKickSpeedAndDirectionOver20Seeds) {
  const Rig rig;
  for (robot::Foot foot : {robot::Foot::right, robot::Foot::left}) {
    std::vector<double> speed, dir;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const KickResult r = kick(rig, foot, {3.0, 0.0}, jitter_of(seed), 500.0, 0.3);
      ASSERT_TRUE(r.touched) << "seed " << seed;
      speed.push_back(r.speed_mps);
      dir.push_back(r.direction_rad / kDeg);
    }
    const Stats v = stats(speed), d = stats(dir);
    std::cout << "[kick_world] " << (foot == robot::Foot::right ? "right" : "left")
              << " foot, 500 Hz, ball +-1 cm, yaw +-5 deg, " << kSeeds << " seeds: speed mean "
              << v.mean << " m/s, sd " << v.sd << " (min " << v.min << ", max " << v.max
              << "); direction error mean " << d.mean << " deg, sd " << d.sd << " (min " << d.min
              << ", max " << d.max << ")\n";
    // Measured (Release build, both feet alike: the ball leaves along the flat toe face's
    // normal, so a lateral offset does not change it): speed mean 3.358 m/s, sd 0.050 (min
    // 3.295, max 3.450); direction error mean +0.08 deg, sd 0.43 (min -0.97, max +1.03).
    // (It read 1.52 deg while Bullet's own rolling friction curved every off-axis ball back
    // onto the x axis; world.cpp now resists rolling about the ball's own axis.)
    // Bounds: every seed within the measured mean +- 4 sd, the 20-seed mean within +- 4 sd /
    // sqrt(20) (a 5 % weaker kick, -0.17 m/s, fails both), the spread under twice measured.
    constexpr double kSpeedMean = 3.358, kSpeedSd = 0.050, kDirMean = 0.08, kDirSd = 0.43;
    EXPECT_GT(v.min, kSpeedMean - 4 * kSpeedSd);
    EXPECT_LT(v.max, kSpeedMean + 4 * kSpeedSd);
    EXPECT_NEAR(v.mean, kSpeedMean, 4 * kSpeedSd / std::sqrt(kSeeds));
    EXPECT_LT(v.sd, 2 * kSpeedSd);
    EXPECT_GT(d.min, kDirMean - 4 * kDirSd);
    EXPECT_LT(d.max, kDirMean + 4 * kDirSd);
    EXPECT_NEAR(d.mean, kDirMean, 4 * kDirSd / std::sqrt(kSeeds));
    EXPECT_LT(d.sd, 2 * kDirSd);
  }
}

// The robot profiles' kick execution error, realised through contact: 200 kicks each (100
// per foot) from the penalty mark with the set-up jitter above, read from where the ball
// crosses the goal line (the aim is straight ahead of the robot) and from its launch speed.
// kidsize must realise its direction sd and relative speed sd within 15 % (the contact's own
// spread, ~0.3 deg and ~1.3 % under ideal, adds in quadrature); ideal must keep the figures
// of DefaultKickSpeedAndDirectionOver20Seeds. Measured: kidsize 4.94 deg and 0.055 (gain of
// the ball's direction on the drawn body turn 0.97), ideal 0.25 deg and 0.013.
TEST(KickWorld, ProfilesRealiseTheirKickErrorOver200Kicks) {
  const Rig rig;
  for (const char* name : {"kidsize", "ideal"}) {
    const robot::RobotProfile profile =
        robot::load_robot_profile(kSource + "/assets/profiles/" + name + ".yaml");
    std::vector<double> speed, dir, yaw, scale, launch;
    for (int seed = 1; seed <= 200; ++seed) {
      const robot::Foot foot = seed % 2 ? robot::Foot::right : robot::Foot::left;
      const Jitter j = jitter_of(seed);
      const KickResult r = kick(rig, foot, {3.0, 0.0}, j, 500.0, 1.5, profile.gait, seed);
      ASSERT_TRUE(r.touched) << name << " seed " << seed;
      if (!r.crossing_y) {
        std::cout << "[kick_world] " << name << " seed " << seed << ": no crossing, speed "
                  << r.speed_mps << " m/s, hip yaw " << r.drawn_yaw_rad / kDeg << " deg, roll "
                  << r.roll_m << " m\n";
        continue;
      }
      speed.push_back(r.speed_mps);
      yaw.push_back(r.drawn_yaw_rad / kDeg);
      launch.push_back(r.direction_rad / kDeg);
      scale.push_back(r.drawn_speed_scale);
      // From the ball's start (the mark) to its crossing, against the robot's heading.
      dir.push_back(std::remainder(std::atan2(*r.crossing_y, 1.5) - j.yaw_rad, 2 * M_PI) / kDeg);
    }
    const Stats v = stats(speed), d = stats(dir);
    std::cout << "[kick_world] " << name << " gains: direction per body turn " << slope(yaw, dir)
              << " (launch " << slope(yaw, launch) << ")"
              << ", speed per swing speed " << slope(scale, speed) / v.mean << "\n";
    std::cout << "[kick_world] " << name << ", 200 kicks: direction mean " << d.mean << " deg, sd "
              << d.sd << " (profile " << profile.gait.kick_direction_sd_rad / kDeg
              << "); speed mean " << v.mean << " m/s, relative sd " << v.sd / v.mean << " (profile "
              << profile.gait.kick_speed_rel_sd << ")\n";
    if (std::string(name) == "kidsize") {
      EXPECT_NEAR(d.sd, profile.gait.kick_direction_sd_rad / kDeg,
                  0.15 * profile.gait.kick_direction_sd_rad / kDeg);
      EXPECT_NEAR(v.sd / v.mean, profile.gait.kick_speed_rel_sd,
                  0.15 * profile.gait.kick_speed_rel_sd);
      EXPECT_NEAR(d.mean, 0.0, 4 * d.sd / std::sqrt(200.0));  // unbiased
    } else {
      // The figures of the 20-seed test: speed 3.358 m/s sd 0.050, direction sd 0.43 deg;
      // the mean within 4 standard errors, the spreads under twice those.
      EXPECT_NEAR(v.mean, 3.358, 4 * 0.050 / std::sqrt(200.0));
      EXPECT_LT(v.sd, 2 * 0.050);
      EXPECT_LT(d.sd, 2 * 0.43);
    }
  }
}

// The behaviour picks a strength for the ball speed it wants (behavior/options/shoot.cpp):
// speed = strength * the full kick's. The swing keys last 1 / strength as long, so the foot
// and, through contact, the ball move strength times as fast.
TEST(KickWorld, BallSpeedIsProportionalToTheStrength) {
  const Rig rig;
  const double full = kick(rig, robot::Foot::right, {3.0, 0.0}, Jitter{}, 500.0, 0.3).speed_mps;
  for (double strength : {0.3, 0.5, 0.75}) {
    const double v =
        kick(rig, robot::Foot::right, {3.0, 0.0}, Jitter{}, 500.0, 0.3, {}, 1, strength).speed_mps;
    std::cout << "[kick_world] strength " << strength << ": " << v << " m/s (" << v / full
              << " of the full kick's " << full << ")\n";
    EXPECT_NEAR(v / full, strength, 0.1 * strength);
  }
}

// A mis-hit: the ball not where the robot believes. Up to 2 cm beside the kicking foot's
// line the flat toe face meets it (full speed, straight); further out the toe's edge does,
// turning it away and, further still, slowing it. Measured (right foot, ball to its left):
// 0 and 2 cm 3.38 m/s at 0 deg; 4 cm 3.34 m/s at +6.0 deg; 6 cm 3.10 at +19.2; 8 cm 2.33 at
// +31.0. Bounds at half those effects.
TEST(KickWorld, ABallBesideTheFootIsMisHit) {
  const Rig rig;
  std::vector<KickResult> r;
  for (double off : {0.0, 0.02, 0.04, 0.06, 0.08}) {
    Jitter j;
    j.offset.y() = off;  // toward the robot's left: beside the right foot's line
    r.push_back(kick(rig, robot::Foot::right, {3.0, 0.0}, j, 500.0, 0.3));
    std::cout << "[kick_world] ball " << off * 100
              << " cm beside the right foot: " << r.back().speed_mps << " m/s, direction "
              << r.back().direction_rad / kDeg << " deg\n";
    ASSERT_TRUE(r.back().touched) << off;
  }
  for (int i : {0, 1}) {
    EXPECT_GT(r[i].speed_mps, 3.2) << i;
    EXPECT_LT(std::abs(r[i].direction_rad / kDeg), 1.0) << i;
  }
  EXPECT_GT(r[2].direction_rad / kDeg, 3.0);
  EXPECT_GT(r[3].direction_rad / kDeg, 9.5);
  EXPECT_GT(r[4].direction_rad / kDeg, 15.0);
  EXPECT_LT(r[4].speed_mps, r[0].speed_mps - 0.5 * (r[0].speed_mps - 2.33));
}

TEST(KickWorld, BallCarriesFromThePenaltyMarkIntoTheGoalAndRollsPast1500mm) {
  const Rig rig;
  for (robot::Foot foot : {robot::Foot::right, robot::Foot::left}) {
    const KickResult into_goal = kick(rig, foot, {3.0, 0.0}, Jitter{}, 500.0, 3.0);
    EXPECT_TRUE(into_goal.crossed_goal_line);
    const KickResult open = kick(rig, foot, {-2.0, 0.0}, Jitter{}, 500.0, 15.0);
    std::cout << "[kick_world] " << (foot == robot::Foot::right ? "right" : "left")
              << " foot: roll distance on the open field " << open.roll_m << " m\n";
    EXPECT_GT(open.roll_m, 1.5);
  }
}

TEST(KickWorld, BallSpeedChangesAtMost10PercentBetween240And480Hz) {
  const Rig rig;
  for (robot::Foot foot : {robot::Foot::right, robot::Foot::left}) {
    std::vector<double> v240, v480;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      v240.push_back(kick(rig, foot, {3.0, 0.0}, jitter_of(seed), 240.0, 0.3).speed_mps);
      v480.push_back(kick(rig, foot, {3.0, 0.0}, jitter_of(seed), 480.0, 0.3).speed_mps);
    }
    const double a = stats(v240).mean, b = stats(v480).mean;
    std::cout << "[kick_world] " << (foot == robot::Foot::right ? "right" : "left") << " foot, "
              << kSeeds << " seeds: mean speed " << a << " m/s at 240 Hz, " << b
              << " m/s at 480 Hz (" << 100.0 * (a - b) / b << " %)\n";
    EXPECT_LT(std::abs(a - b) / b, 0.10);
    for (int i = 0; i < kSeeds; ++i) EXPECT_LT(std::abs(v240[i] - v480[i]) / v480[i], 0.10) << i;
  }
}

}  // namespace
}  // namespace spotkick::sim
