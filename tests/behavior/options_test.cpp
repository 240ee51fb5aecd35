#include "behavior/options/adjust_direction.hpp"
#include "behavior/options/adjust_foot.hpp"
#include "behavior/options/approach_ball.hpp"
#include "behavior/options/find_ball.hpp"
#include "behavior/options/shoot.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "behavior/approach_planner.hpp"
#include "behavior/shot_planner.hpp"

namespace spotkick::behavior {
namespace {

using Kind = robot::MotionRequest::Kind;

// One tick's inputs and the state an option works on; tick(o, t) runs option O at time T.
struct Bench {
  BehaviorInput in;
  WorldBelief belief;
  BehaviorParams params;
  FieldInfo field;
  OptionContext ctx() { return {in, belief, params, field}; }
  void enter(Option& o, double t) {
    in.time_s = t;
    o.enter(ctx());
  }
  OptionOutput tick(Option& o, double t) {
    in.time_s = t;
    OptionContext c = ctx();
    return o.tick(c);
  }
};

// The head looking at a field point, by hand: camera 0.465 m up at the robot origin.
void expect_looks_at(const robot::HeadRequest& h, const WorldBelief& b, const Eigen::Vector2d& p,
                     double z) {
  const Eigen::Vector2d rel = b.to_robot(p);
  EXPECT_NEAR(h.pan_rad, std::atan2(rel.y(), rel.x()), 1e-12);
  EXPECT_NEAR(h.tilt_rad, std::atan2(0.465 - z, rel.norm()), 1e-12);
}

void expect_walk(const robot::MotionRequest& m, const robot::WalkRequest& w) {
  ASSERT_EQ(m.kind, Kind::walk);
  EXPECT_NEAR(m.walk.vx_mps, w.vx_mps, 1e-12);
  EXPECT_NEAR(m.walk.vy_mps, w.vy_mps, 1e-12);
  EXPECT_NEAR(m.walk.omega_radps, w.omega_radps, 1e-12);
}

TEST(FindBall, ScansThenTurnsAfterScanTurnAfterSAndScansAgainAfterSixSeconds) {
  Bench s;
  s.params.scan_turn_after_s = 2.5;  // the parameter, not the default 4 s
  FindBall o;
  s.enter(o, 10.0);
  EXPECT_EQ(o.child(), "scan");
  // Pan 1.5 sin(2 pi t / 4): +1.5 at 1 s, -1.5 at 3 s; tilt 0.35 in the first 2 s of 4.
  OptionOutput out = s.tick(o, 11.0);
  EXPECT_FALSE(out.looking_at_ball);
  EXPECT_EQ(out.motion.kind, Kind::stand);
  EXPECT_NEAR(out.head.pan_rad, 1.5, 1e-12);
  EXPECT_EQ(out.head.tilt_rad, 0.35);
  out = s.tick(o, 12.5);
  EXPECT_EQ(o.child(), "scan");  // 2.5 s is not yet past 2.5 s
  EXPECT_NEAR(out.head.pan_rad, 1.5 * std::sin(2 * M_PI * 2.5 / 4), 1e-12);
  EXPECT_EQ(out.head.tilt_rad, 0.85);
  out = s.tick(o, 12.75);
  EXPECT_EQ(o.child(), "turn");
  expect_walk(out.motion, {0.0, 0.0, 0.5});
  out = s.tick(o, 13.75);  // the sweep restarts with the child: 1 s into "turn"
  EXPECT_NEAR(out.head.pan_rad, 1.5, 1e-12);
  expect_walk(out.motion, {0.0, 0.0, 0.5});
  s.tick(o, 18.75);  // 6 s into "turn": not yet past
  EXPECT_EQ(o.child(), "turn");
  out = s.tick(o, 18.875);
  EXPECT_EQ(o.child(), "scan");
  EXPECT_EQ(out.motion.kind, Kind::stand);
}

TEST(ApproachBall, WalksToTheStandoffBehindTheBallOnTheTargetLine) {
  Bench s;
  ApproachBall o;
  s.enter(o, 0.0);
  EXPECT_EQ(o.child(), "walk_to_ball");
  // No ball believed: stand, head at its default.
  OptionOutput out = s.tick(o, 0.0);
  EXPECT_EQ(out.motion.kind, Kind::stand);
  EXPECT_EQ(out.head.pan_rad, robot::HeadRequest{}.pan_rad);
  EXPECT_EQ(out.head.tilt_rad, robot::HeadRequest{}.tilt_rad);
  // Straight behind the ball: stand-off (2.7, 0), 1.7 m ahead, no heading error, so
  // vx = 1.2 * 1.7 and nothing else.
  s.belief.robot = {1.0, 0.0, 0.0};
  s.belief.ball = Eigen::Vector2d(3.0, 0.0);
  s.belief.frames_since_ball = 0;  // just seen
  s.belief.target = {4.5, 0.0};
  out = s.tick(o, 0.1);
  EXPECT_TRUE(out.looking_at_ball);
  expect_walk(out.motion, {1.2 * 1.7, 0.0, 0.0});
  expect_looks_at(out.head, s.belief, *s.belief.ball, s.field.ball_radius_m);
  // Anywhere else: the planner's command toward standoff_pose at approach_standoff_m.
  s.belief.robot = {2.2, 0.9, -0.4};
  s.belief.target = {4.5, -0.6};
  s.params.approach_standoff_m = 0.4;
  out = s.tick(o, 0.2);
  const robot::Pose2 goal = standoff_pose(*s.belief.ball, s.belief.target, 0.4);
  expect_walk(out.motion,
              walk_command(s.belief.robot, goal, *s.belief.ball, s.belief.target, s.params));
  expect_looks_at(out.head, s.belief, *s.belief.ball, s.field.ball_radius_m);
}

// Runs AdjustDirection through its three looks (look_goal_s 1.5: 0.5 s each).
void look_at_goal(Bench& s, AdjustDirection& o) {
  s.params.look_goal_s = 1.5;
  s.belief.robot = {3.2, 0.3, 0.2};
  s.belief.ball = Eigen::Vector2d(3.5, 0.2);
  s.belief.frames_since_ball = 0;  // just seen
  s.enter(o, 1.0);
  EXPECT_FALSE(s.belief.target_chosen);
  EXPECT_TRUE(s.belief.collect_posts);
  const std::pair<const char*, Eigen::Vector2d> looks[] = {{"look_left_post", s.belief.left_post},
                                                           {"look_right_post", s.belief.right_post},
                                                           {"look_keeper", s.belief.goal_mid()}};
  for (int i = 0; i < 3; ++i) {
    const OptionOutput out = s.tick(o, 1.0 + 0.5 * i + 0.25);  // mid-look
    EXPECT_EQ(o.child(), looks[i].first);
    EXPECT_FALSE(out.looking_at_ball);
    EXPECT_EQ(out.motion.kind, Kind::stand);
    expect_looks_at(out.head, s.belief, looks[i].second, 0.0);
    EXPECT_FALSE(s.belief.target_chosen);
    s.tick(o, 1.0 + 0.5 * (i + 1));  // the look ends
  }
  EXPECT_EQ(o.child(), "circle");
  EXPECT_TRUE(s.belief.target_chosen);
  EXPECT_FALSE(s.belief.collect_posts);
}

TEST(AdjustDirection, WithoutAKeeperAimsAtTheGoalLineMid) {
  Bench s;
  AdjustDirection o;
  look_at_goal(s, o);
  EXPECT_LT((s.belief.target - Eigen::Vector2d(4.5, 0.0)).norm(), 1e-12);
  // Then it circles like q1 toward the chosen target, head back on the ball.
  const OptionOutput out = s.tick(o, 3.0);
  EXPECT_TRUE(out.looking_at_ball);
  const robot::Pose2 goal = standoff_pose(*s.belief.ball, s.belief.target, 0.30);
  expect_walk(out.motion,
              walk_command(s.belief.robot, goal, *s.belief.ball, s.belief.target, s.params));
}

// The paper's table leaves q2 on w4 only: a ball lost while circling (a fall bumped it away)
// must be searched for inside the option, or the robot stares at where it was until the
// time limit (seen in the gate: 6 timeouts in 750 kidsize episodes).
TEST(AdjustDirection, ABallLostWhileCirclingIsSearchedForStandingThenApproachedAgain) {
  Bench s;
  AdjustDirection o;
  look_at_goal(s, o);
  s.belief.frames_since_ball = s.params.search_after_frames;  // a second of looking in vain
  for (const double t : {5.0, 6.0, 7.0, 8.5}) {
    const OptionOutput out = s.tick(o, t);
    EXPECT_EQ(o.child(), "circle");
    EXPECT_EQ(out.motion.kind, Kind::stand) << t;
    EXPECT_FALSE(out.looking_at_ball);  // a frame without the ball is not "more lost"
    const robot::HeadRequest sweep = scan_head(t);
    EXPECT_EQ(out.head.pan_rad, sweep.pan_rad);
    EXPECT_EQ(out.head.tilt_rad, sweep.tilt_rad);
  }
  EXPECT_NEAR(s.tick(o, 6.0).head.pan_rad, 1.5 * std::sin(2.0 * M_PI * 6.0 / 4.0), 1e-12);
  // One frame short of searching (still looking where it was), or seen again: it walks to
  // the standoff, head on the ball.
  s.belief.frames_since_ball = s.params.search_after_frames - 1;
  const OptionOutput out = s.tick(o, 9.0);
  EXPECT_TRUE(out.looking_at_ball);
  const robot::Pose2 goal = standoff_pose(*s.belief.ball, s.belief.target, 0.30);
  expect_walk(out.motion,
              walk_command(s.belief.robot, goal, *s.belief.ball, s.belief.target, s.params));
}

TEST(AdjustDirection, AdoptsTheSeenPostsThenAimsAwayFromTheKeeper) {
  Bench s;
  // Keeper standing at field y = 0.5, half width 0.15; one left-post sighting 0.1 m left of
  // the believed post: both posts shift by 0.1 before the keeper is placed on the goal line.
  for (double t : {0.0, 0.5, 1.0}) s.belief.keeper_track.push_back({t, Eigen::Vector2d(4.5, 0.5)});
  s.belief.keeper_half_width_m = 0.15;
  s.belief.post_sum[0] = Eigen::Vector2d(4.55, 1.45);
  s.belief.post_count[0] = 1;
  AdjustDirection o;
  look_at_goal(s, o);
  EXPECT_LT((s.belief.left_post - Eigen::Vector2d(4.55, 1.45)).norm(), 1e-12);
  EXPECT_LT((s.belief.right_post - Eigen::Vector2d(4.55, -1.25)).norm(), 1e-12);
  // Keeper 0.4 m left of the new mid, interval [0.25, 0.55]. Margin 0.07 + 0.15; the gaps:
  // right [-1.08, 0.03] (1.11 wide), left [0.77, 1.08]. Aim at the right gap's middle,
  // -0.525 from the goal line mid (4.5, 0.1).
  EXPECT_NEAR(s.belief.target.x(), 4.5, 1e-12);
  EXPECT_NEAR(s.belief.target.y(), 0.1 - 0.525, 1e-12);
}

TEST(AdjustFoot, ChoosesTheLeftFootWhenTheBallIsAtYNonNegativeInTheRobotFrame) {
  struct Case {
    double yaw, ball_y;  // robot heading; ball 0.3 m ahead and BALL_Y to the left of it
    robot::Foot foot;
  };
  // y = 0 exactly is the left foot; turned 90 degrees, robot-frame y is field -x.
  for (const Case& c :
       {Case{0.0, 0.0, robot::Foot::left}, Case{0.0, -0.01, robot::Foot::right},
        Case{M_PI / 2, 0.03, robot::Foot::left}, Case{M_PI / 2, -0.03, robot::Foot::right}}) {
    Bench s;
    s.belief.robot = {2.0, 1.0, c.yaw};
    s.belief.ball =
        Eigen::Vector2d(2.0, 1.0) + Eigen::Rotation2Dd(c.yaw) * Eigen::Vector2d(0.3, c.ball_y);
    s.belief.foot = c.foot == robot::Foot::left ? robot::Foot::right : robot::Foot::left;
    AdjustFoot o;
    s.enter(o, 0.0);
    EXPECT_EQ(o.child(), "choose_foot");
    s.tick(o, 0.0);
    EXPECT_EQ(o.child(), "creep");
    EXPECT_EQ(s.belief.foot, c.foot) << c.yaw << " " << c.ball_y;
  }
}

TEST(AdjustFoot, CreepsAtEightTenthsSpeedToTheKickPoseAndStopsWithinHalfTheTolerances) {
  Bench s;
  AdjustFoot o;
  s.enter(o, 0.0);
  s.tick(o, 0.0);  // no ball: nothing chosen yet
  EXPECT_EQ(o.child(), "choose_foot");
  s.belief.robot = {3.3, 0.1, 0.05};
  s.belief.ball = Eigen::Vector2d(3.6, 0.05);  // right of the robot: right foot
  s.belief.target = {4.5, -0.4};
  OptionOutput out = s.tick(o, 0.1);
  ASSERT_EQ(s.belief.foot, robot::Foot::right);
  const robot::Pose2 kp = kick_pose(*s.belief.ball, s.belief.target, robot::Foot::right, s.params);
  expect_walk(out.motion,
              walk_command(s.belief.robot, kp, *s.belief.ball, s.belief.target, s.params, 0.8));
  // The foot is chosen once: the ball now left of the robot does not change it.
  s.belief.ball = Eigen::Vector2d(3.6, 0.3);
  s.tick(o, 0.2);
  EXPECT_EQ(s.belief.foot, robot::Foot::right);
  // At the kick pose, or 0.4 of the x tolerance from it: stand. 0.6 of it: walk.
  s.belief.ball = Eigen::Vector2d(3.6, 0.05);
  const robot::Pose2 at = kick_pose(*s.belief.ball, s.belief.target, robot::Foot::right, s.params);
  for (const auto& [fraction, kind] :
       {std::pair{0.0, Kind::stand}, std::pair{0.4, Kind::stand}, std::pair{0.6, Kind::walk}}) {
    s.belief.robot = at.moved(-fraction * s.params.kick_zone.tol_x_m, 0.0, 0.0);
    EXPECT_EQ(s.tick(o, 0.3).motion.kind, kind) << fraction;
  }
  s.belief.robot = at.moved(0.0, 0.0, 0.6 * s.params.kick_zone.tol_yaw_rad);  // yaw off too far
  EXPECT_EQ(s.tick(o, 0.4).motion.kind, Kind::walk);
  expect_looks_at(s.tick(o, 0.4).head, s.belief, *s.belief.ball, s.field.ball_radius_m);
}

// The strength follows the distance to the target: the ball speed that still arrives at
// arrive_speed_mps, as a fraction of the full kick's, within [0.3, kick.strength].
TEST(Shoot, StrengthFollowsTheDistanceItWants) {
  Bench s;
  s.belief.ball = Eigen::Vector2d(3.0, 0.0);
  s.belief.target = Eigen::Vector2d(4.5, 0.0);  // 1.5 m away
  s.params.kick_arrive_speed_mps = 1.0;
  const OptionContext ctx = s.ctx();
  const double v0 = std::sqrt(1.0 + 2.0 * 0.57 * 1.5);  // 1.637 m/s
  EXPECT_NEAR(kick_strength_for(ctx), v0 / 3.36, 1e-12);
  s.params.kick_arrive_speed_mps = 0.0;
  s.belief.target = Eigen::Vector2d(3.1, 0.0);  // a tap: the weakest kick
  EXPECT_EQ(kick_strength_for(s.ctx()), 0.3);
  s.params.kick_arrive_speed_mps = 5.0;  // the shipped value: always the strongest
  s.params.kick_strength = 0.8;
  EXPECT_EQ(kick_strength_for(s.ctx()), 0.8);
}

TEST(Shoot, RequestsOneKickWithTheChosenFootAndStrengthThenWatches) {
  Bench s;
  s.belief.ball = Eigen::Vector2d(3.0, 0.1);
  s.belief.foot = robot::Foot::left;
  s.params.kick_strength = 0.6;
  s.in.kicks_done = 2;  // kicks before this state do not count
  Shoot o;
  s.enter(o, 5.0);
  EXPECT_EQ(o.child(), "kick");
  OptionOutput out = s.tick(o, 5.0);
  ASSERT_EQ(out.motion.kind, Kind::kick);
  EXPECT_EQ(out.motion.kick.foot, robot::Foot::left);
  EXPECT_EQ(out.motion.kick.strength, 0.6);
  expect_looks_at(out.head, s.belief, *s.belief.ball, s.field.ball_radius_m);
  s.in.kicking = true;  // playing: no second request
  EXPECT_EQ(s.tick(o, 5.1).motion.kind, Kind::stand);
  EXPECT_EQ(o.child(), "kick");
  s.in.kicking = false;
  s.in.kicks_done = 3;  // finished
  EXPECT_EQ(s.tick(o, 5.6).motion.kind, Kind::stand);
  EXPECT_EQ(o.child(), "watch");
  EXPECT_EQ(s.tick(o, 6.0).motion.kind, Kind::stand);
  EXPECT_EQ(o.child(), "watch");
}

TEST(Done, WaitsStandingWithTheHeadOnTheBall) {
  Bench s;
  s.belief.robot = {4.0, -0.5, 0.3};
  s.belief.ball = Eigen::Vector2d(4.7, 0.2);
  Done o;
  s.enter(o, 0.0);
  for (double t : {0.0, 1.0, 30.0}) {
    const OptionOutput out = s.tick(o, t);
    EXPECT_EQ(o.child(), "wait");
    EXPECT_EQ(out.motion.kind, Kind::stand);
    EXPECT_TRUE(out.looking_at_ball);
    expect_looks_at(out.head, s.belief, *s.belief.ball, s.field.ball_radius_m);
  }
}

}  // namespace
}  // namespace spotkick::behavior
