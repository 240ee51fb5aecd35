// What the behaviour believes about the world between ticks: the ball kept in the field
// frame through odometry (so it survives frames where it is not seen, e.g. under the
// feet), the keeper, and the decisions taken so far (aim point, kicking foot).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>

#include "behavior/behavior_types.hpp"

namespace spotkick::behavior {

struct WorldBelief {
  robot::Pose2 robot;                     ///< odometry pose
  std::optional<Eigen::Vector2d> ball;    ///< field frame, last seen
  int frames_since_ball = 1 << 20;        ///< control ticks since the ball was seen
  std::optional<Eigen::Vector2d> keeper;  ///< field frame, last seen
  double keeper_half_width_m = 0.15;
  /// Keeper sightings (time, field y) of the last keeper_window_s: a moving keeper is
  /// planned around by the whole interval it swept, since its position when the ball
  /// arrives is seconds away from any sighting.
  std::deque<std::pair<double, Eigen::Vector2d>> keeper_track;
  double keeper_window_s = 6.0;
  /// The interval is also stretched to where the keeper's recent velocity (a line fitted to
  /// the last keeper_velocity_window_s of sightings) takes it in keeper_lead_s: lead it.
  double keeper_velocity_window_s = 1.0;
  double keeper_lead_s = 1.5;
  double ball_jump_m = 0.5;       ///< see BeliefParams
  double lost_ball_jump_m = 2.0;  ///< see BeliefParams
  int lost_frames = 10;           ///< BehaviorParams::lost_frames: the ball counts as lost
  double post_match_m = 0.6;
  /// Takes the tracking and filtering numbers of P.
  void configure(const BeliefParams& p);
  /// The interval the keeper's body covered in the window, as offsets along the goal line
  /// from the goal's mid point toward the left post (nullopt: never seen).
  std::optional<std::pair<double, double>> keeper_swept() const;
  /// Goal posts (their axes, as the field defines them) in the odometry frame: where the
  /// field says until q2 sees them, then where vision saw them, so the aim survives odometry
  /// drift.
  Eigen::Vector2d left_post = Eigen::Vector2d(4.55, 1.35);
  Eigen::Vector2d right_post = Eigen::Vector2d(4.55, -1.35);
  double post_radius_m = 0.05;  ///< turns a post percept's foot into the axis
  Eigen::Vector2d post_sum[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  ///< L, R
  int post_count[2] = {0, 0};
  bool collect_posts = false;  ///< q2 is looking at the goal: accumulate post sightings
  Eigen::Vector2d target = Eigen::Vector2d(4.5, 0.0);  ///< chosen aim point
  bool target_chosen = false;  ///< q2 has looked at the goal and chosen the target
  double aim_offset_m = 0.0;   ///< the target along the goal line from its mid point (+ left)
  /// The caller's aim along the goal line (PenaltyBehavior::set_aim), used instead of the
  /// shot planner's when set.
  std::optional<double> aim_override_m;
  robot::Foot foot = robot::Foot::right;  ///< chosen kicking foot

  /// Folds one tick's input into the belief. A frame without the ball counts toward
  /// "lost" only when HEAD_ON_BALL (the head was pointed at the believed ball).
  void update(const BehaviorInput& in, bool head_on_ball);
  /// Mid point of the goal and unit vector from the right to the left post.
  Eigen::Vector2d goal_mid() const { return 0.5 * (left_post + right_post); }
  Eigen::Vector2d goal_axis() const { return (left_post - right_post).normalized(); }
  /// Mid point of the goal line: one post radius in front of goal_mid (toward the field).
  /// Aim points lie on this line.
  Eigen::Vector2d goal_line_mid() const {
    const Eigen::Vector2d a = goal_axis();
    return goal_mid() + post_radius_m * Eigen::Vector2d(-a.y(), a.x());
  }
  /// Replaces the believed posts by the average of the sightings collected (either post
  /// alone corrects the goal's position; both also its direction).
  void adopt_seen_posts();
  /// A field-frame point in the robot frame.
  Eigen::Vector2d to_robot(const Eigen::Vector2d& field) const;
  /// A robot-frame point in the field frame.
  Eigen::Vector2d to_field(const Eigen::Vector2d& robot_frame) const;
};

}  // namespace spotkick::behavior
