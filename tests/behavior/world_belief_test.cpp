#include "behavior/world_belief.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace spotkick::behavior {
namespace {

// The robot frame written out independently of WorldBelief: field = T(x, y) * R(yaw) * robot.
Eigen::Vector2d field_of(const robot::Pose2& p, const Eigen::Vector2d& r) {
  return Eigen::Vector2d(p.x, p.y) + Eigen::Rotation2Dd(p.yaw) * r;
}
Eigen::Vector2d robot_of(const robot::Pose2& p, const Eigen::Vector2d& f) {
  return Eigen::Rotation2Dd(-p.yaw) * (f - Eigen::Vector2d(p.x, p.y));
}

BehaviorInput at(double t, const robot::Pose2& pose) {
  BehaviorInput in;
  in.time_s = t;
  in.odometry = pose;
  return in;
}

void see_ball(BehaviorInput& in, const Eigen::Vector2d& robot_frame) {
  in.percepts.ball.status = vision::SeenStatus::seen;
  in.percepts.ball.position_m = robot_frame;
}

TEST(WorldBelief, ToFieldAndToRobotAreAPlanarRigidMotionAndItsInverse) {
  WorldBelief b;
  b.robot = {1.2, -0.7, 2.3};
  for (const Eigen::Vector2d& r : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                   Eigen::Vector2d(0.3, -2.1), Eigen::Vector2d(-4, 5)}) {
    const Eigen::Vector2d f = b.to_field(r);
    EXPECT_LT((f - field_of(b.robot, r)).norm(), 1e-12) << r.transpose();
    EXPECT_LT((b.to_robot(f) - r).norm(), 1e-12) << r.transpose();
    EXPECT_LT((b.to_robot(r) - robot_of(b.robot, r)).norm(), 1e-12) << r.transpose();
  }
  // Facing +y (yaw 90 deg): one metre ahead is +y in the field, one to the left is -x.
  b.robot = {2, 1, M_PI / 2};
  EXPECT_LT((b.to_field({1, 0}) - Eigen::Vector2d(2, 2)).norm(), 1e-12);
  EXPECT_LT((b.to_field({0, 1}) - Eigen::Vector2d(1, 1)).norm(), 1e-12);
}

TEST(WorldBelief, BallIsKeptInTheFieldFrameAndLostFramesCountOnlyWhileLookingAtIt) {
  WorldBelief b;
  EXPECT_EQ(b.frames_since_ball, 1 << 20);
  b.update(at(0, {}), true);  // never seen: the count saturates instead of growing
  EXPECT_EQ(b.frames_since_ball, 1 << 20);
  BehaviorInput in = at(0.1, {0, 0, 0});
  see_ball(in, {1.0, 0.2});
  b.update(in, true);
  ASSERT_TRUE(b.ball);
  EXPECT_EQ(*b.ball, Eigen::Vector2d(1.0, 0.2));
  EXPECT_EQ(b.frames_since_ball, 0);
  // The robot walks and turns; the ball is not seen. It stays put in the field.
  const robot::Pose2 moved{0.5, -0.3, M_PI / 2};
  b.update(at(0.2, moved), false);  // looking away: not lost
  EXPECT_EQ(b.frames_since_ball, 0);
  for (int i = 0; i < 3; ++i) b.update(at(0.3 + 0.1 * i, moved), true);
  EXPECT_EQ(b.frames_since_ball, 3);
  EXPECT_LT((*b.ball - Eigen::Vector2d(1.0, 0.2)).norm(), 1e-12);
  EXPECT_LT((b.to_robot(*b.ball) - robot_of(moved, {1.0, 0.2})).norm(), 1e-12);
  // Seen again from the new pose: stored in the field frame, count reset.
  in = at(0.7, moved);
  see_ball(in, {0.4, -0.1});
  b.update(in, true);
  EXPECT_LT((*b.ball - field_of(moved, {0.4, -0.1})).norm(), 1e-12);
  EXPECT_EQ(b.frames_since_ball, 0);
}

TEST(WorldBelief, AFarBallWhileLookingAwayIsIgnoredButNotWhileLookingAtIt) {
  WorldBelief b;
  b.ball = Eigen::Vector2d(2.0, 0.0);
  b.frames_since_ball = 4;
  BehaviorInput in = at(0, {});
  see_ball(in, {2.6, 0.0});  // 0.6 m from the believed ball, ball_jump_m is 0.5
  b.update(in, false);
  EXPECT_EQ(*b.ball, Eigen::Vector2d(2.0, 0.0));
  EXPECT_EQ(b.frames_since_ball, 4);  // ignored, and not counted as lost while looking away
  see_ball(in, {2.0, 0.4});           // 0.4 m: plausible
  b.update(in, false);
  EXPECT_EQ(*b.ball, Eigen::Vector2d(2.0, 0.4));
  EXPECT_EQ(b.frames_since_ball, 0);
  see_ball(in, {3.5, -1.0});  // head on the ball: a jump is believed
  b.update(in, true);
  EXPECT_EQ(*b.ball, Eigen::Vector2d(3.5, -1.0));
  BeliefParams p;
  p.ball_jump_m = 1.0;  // configure() takes the threshold
  b.configure(p);
  see_ball(in, {3.5, -0.2});  // 0.8 m away, now within the threshold
  b.update(in, false);
  EXPECT_EQ(*b.ball, Eigen::Vector2d(3.5, -0.2));
}

// A lost ball's belief is stale: the search (looking away) takes a sighting up to
// lost_ball_jump_m from it, not only ball_jump_m.
TEST(WorldBelief, OnceTheBallIsLostAFartherSightingIsTakenWhileLookingAway) {
  WorldBelief b;
  b.ball = Eigen::Vector2d(3.0, 0.0);
  b.frames_since_ball = b.lost_frames - 1;  // not yet lost
  BehaviorInput in = at(0, {});
  see_ball(in, {3.5, 0.5});  // 0.71 m away: beyond ball_jump_m
  b.update(in, false);
  EXPECT_EQ(*b.ball, Eigen::Vector2d(3.0, 0.0));
  b.frames_since_ball = b.lost_frames;  // lost now
  see_ball(in, {5.2, 0.0});             // 2.2 m: beyond lost_ball_jump_m (2.0), still false
  b.update(in, false);
  EXPECT_EQ(*b.ball, Eigen::Vector2d(3.0, 0.0));
  see_ball(in, {3.5, 0.5});  // the bumped ball
  b.update(in, false);
  EXPECT_EQ(*b.ball, Eigen::Vector2d(3.5, 0.5));
  EXPECT_EQ(b.frames_since_ball, 0);
  BeliefParams p;
  p.lost_ball_jump_m = 0.5;  // configure() takes the threshold
  b.configure(p);
  b.frames_since_ball = b.lost_frames;
  see_ball(in, {4.2, 0.5});  // 0.7 m from the believed one
  b.update(in, false);
  EXPECT_EQ(*b.ball, Eigen::Vector2d(3.5, 0.5));
}

TEST(WorldBelief, KeeperTrackKeepsTheLastKeeperWindowSeconds) {
  WorldBelief b;
  const robot::Pose2 pose{1.0, 0.5, 0.3};
  for (int t = 0; t <= 10; ++t) {
    BehaviorInput in = at(t, pose);
    in.percepts.keeper.status = vision::SeenStatus::seen;
    in.percepts.keeper.position_m = robot_of(pose, {4.5, 0.1 * t});
    in.percepts.keeper.half_width_m = 0.12;
    b.update(in, true);
  }
  ASSERT_TRUE(b.keeper);
  EXPECT_LT((*b.keeper - Eigen::Vector2d(4.5, 1.0)).norm(), 1e-12);
  EXPECT_EQ(b.keeper_half_width_m, 0.12);
  // Window 6 s at t = 10: sightings at t >= 4 stay (7 of them).
  ASSERT_EQ(b.keeper_track.size(), 7u);
  EXPECT_EQ(b.keeper_track.front().first, 4.0);
  EXPECT_LT((b.keeper_track.front().second - Eigen::Vector2d(4.5, 0.4)).norm(), 1e-12);
  b.keeper_window_s = 2.0;
  b.update(at(11, pose), true);  // no sighting, but the window still slides: t >= 9
  ASSERT_EQ(b.keeper_track.size(), 2u);
  EXPECT_EQ(b.keeper_track.front().first, 9.0);
}

TEST(WorldBelief, KeeperSweptIsTheSpanOfSightingsLedByTheFittedVelocity) {
  WorldBelief b;
  EXPECT_FALSE(b.keeper_swept());
  // Goal moved 0.2 m left: offsets are measured from its mid point (y = 0.2).
  b.left_post = {4.55, 1.55};
  b.right_post = {4.55, -1.15};
  b.keeper_half_width_m = 0.12;
  // Keeper at y = -0.1 + 0.2 t for t = 0 .. 2 s (times exact in binary): offset -0.3 + 0.2 t.
  for (int i = 0; i <= 16; ++i) {
    const double t = i / 8.0;
    b.keeper_track.push_back({t, Eigen::Vector2d(4.5, -0.1 + 0.2 * t)});
  }
  // Span of sightings [-0.3, 0.1]; velocity 0.2 m/s over the last 1 s; lead 1.5 s takes the
  // last offset 0.1 to 0.1 + 0.2 * 1.5 = 0.4. Widened by the half width 0.12.
  auto s = b.keeper_swept();
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->first, -0.3 - 0.12, 1e-9);
  EXPECT_NEAR(s->second, 0.4 + 0.12, 1e-9);
  // No lead: the span alone.
  b.keeper_lead_s = 0.0;
  s = b.keeper_swept();
  EXPECT_NEAR(s->first, -0.42, 1e-9);
  EXPECT_NEAR(s->second, 0.1 + 0.12, 1e-9);
  // Moving the other way, the lead stretches the low end: from 0.3 at 0.2 m/s to -0.1,
  // then 1.5 s further to -0.4.
  b.keeper_lead_s = 1.5;
  b.keeper_track.clear();
  for (int i = 0; i <= 16; ++i) {
    const double t = i / 8.0;
    b.keeper_track.push_back({t, Eigen::Vector2d(4.5, 0.5 - 0.2 * t)});
  }
  s = b.keeper_swept();
  EXPECT_NEAR(s->first, -0.1 - 0.3 - 0.12, 1e-9);
  EXPECT_NEAR(s->second, 0.3 + 0.12, 1e-9);
  // Two sightings in the velocity window are too few to fit a line: no lead.
  b.keeper_track.erase(b.keeper_track.begin() + 2, b.keeper_track.end() - 2);
  s = b.keeper_swept();
  EXPECT_NEAR(s->first, -0.1 - 0.12, 1e-9);
}

// The foot a camera at the robot origin sees of a post whose axis is AXIS (field frame),
// written out by hand: the point of the base circle on the line from the axis to the viewer.
Eigen::Vector2d foot_seen(const robot::Pose2& robot, const Eigen::Vector2d& axis, double r) {
  const Eigen::Vector2d viewer(robot.x, robot.y);
  const Eigen::Vector2d foot = axis + r * (viewer - axis).normalized();
  EXPECT_LT((foot - vision::post_foot_from_axis(axis, r, viewer)).norm(), 1e-12);
  return robot_of(robot, foot);
}

TEST(WorldBelief, PostSightingsAreFeetTurnedIntoAxesAveragedAndAdopted) {
  WorldBelief b;
  const robot::Pose2 pose{3.0, 0.4, 0.1};
  const Eigen::Vector2d true_l(4.60, 1.30), true_r(4.60, -1.40);  // believed: (4.55, +-1.35)
  b.update(at(0, pose), true);
  BehaviorInput in = at(0, pose);
  in.percepts.goal.left_post = in.percepts.goal.right_post = vision::SeenStatus::seen;
  in.percepts.goal.left_post_m = foot_seen(pose, true_l, b.post_radius_m);
  in.percepts.goal.right_post_m = foot_seen(pose, true_r, b.post_radius_m);
  b.update(in, false);  // not collecting yet: ignored
  EXPECT_EQ(b.post_count[0] + b.post_count[1], 0);
  b.collect_posts = true;
  // Two sightings of each post, 2 cm either side of the truth: they average to it.
  for (double dy : {0.02, -0.02}) {
    in.percepts.goal.left_post_m = foot_seen(pose, true_l + Eigen::Vector2d(0, dy), 0.05);
    in.percepts.goal.right_post_m = foot_seen(pose, true_r + Eigen::Vector2d(dy, 0), 0.05);
    b.update(in, false);
  }
  // A "left post" 0.7 m from the believed one (post_match_m 0.6) is a false sighting.
  in.percepts.goal.right_post = vision::SeenStatus::not_seen;
  in.percepts.goal.left_post_m = foot_seen(pose, {4.55, 0.65}, 0.05);
  b.update(in, false);
  ASSERT_EQ(b.post_count[0], 2);
  ASSERT_EQ(b.post_count[1], 2);
  b.adopt_seen_posts();
  // Axes, not feet: a foot is 5 cm nearer the robot than the axis.
  EXPECT_LT((b.left_post - true_l).norm(), 1e-9);
  EXPECT_LT((b.right_post - true_r).norm(), 1e-9);
  EXPECT_EQ(b.post_count[0] + b.post_count[1], 0);  // adopting starts afresh
  EXPECT_EQ(b.post_sum[0], Eigen::Vector2d::Zero());
}

TEST(WorldBelief, OnePostSeenShiftsBothAndALonePostGoesToTheNearestSide) {
  WorldBelief b;
  const robot::Pose2 pose{2.5, -0.6, -0.2};
  b.collect_posts = true;
  BehaviorInput in = at(0, pose);
  in.percepts.goal.unknown_post = vision::SeenStatus::seen;
  in.percepts.goal.unknown_post_m = foot_seen(pose, {4.50, -1.25}, 0.05);  // near the right one
  b.update(in, false);
  EXPECT_EQ(b.post_count[0], 0);
  ASSERT_EQ(b.post_count[1], 1);
  b.adopt_seen_posts();
  // Shift (-0.05, +0.10) applied to both: the goal keeps its width and direction.
  EXPECT_LT((b.right_post - Eigen::Vector2d(4.50, -1.25)).norm(), 1e-9);
  EXPECT_LT((b.left_post - Eigen::Vector2d(4.50, 1.45)).norm(), 1e-9);
  // Nothing collected: nothing changes.
  b.adopt_seen_posts();
  EXPECT_LT((b.left_post - Eigen::Vector2d(4.50, 1.45)).norm(), 1e-9);
}

TEST(WorldBelief, GoalMidAxisAndGoalLineMid) {
  WorldBelief b;  // the field's posts: axes at x = 4.55, the goal line at 4.5
  EXPECT_EQ(b.goal_mid(), Eigen::Vector2d(4.55, 0.0));
  EXPECT_LT((b.goal_axis() - Eigen::Vector2d(0, 1)).norm(), 1e-15);
  EXPECT_LT((b.goal_line_mid() - Eigen::Vector2d(FieldInfo{}.goal_line_x_m, 0)).norm(), 1e-12);
  // A goal turned by 45 degrees: the line mid is one radius from the mid, toward the side
  // the robot sees the goal from (left of the right->left direction).
  b.left_post = {5, 2};
  b.right_post = {3, 0};
  b.post_radius_m = 0.1;
  EXPECT_EQ(b.goal_mid(), Eigen::Vector2d(4, 1));
  EXPECT_LT((b.goal_axis() - Eigen::Vector2d(M_SQRT1_2, M_SQRT1_2)).norm(), 1e-15);
  EXPECT_LT((b.goal_line_mid() - Eigen::Vector2d(4 - 0.1 * M_SQRT1_2, 1 + 0.1 * M_SQRT1_2)).norm(),
            1e-12);
}

}  // namespace
}  // namespace spotkick::behavior
