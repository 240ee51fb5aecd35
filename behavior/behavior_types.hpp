// Plain data that flows into and out of the behaviour each control tick.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>

#include "robot/motion_request.hpp"
#include "robot/pose2.hpp"
#include "robot/robot_profile.hpp"
#include "vision/percepts.hpp"

namespace spotkick::behavior {

/// What the referee tells the kicker: nothing yet, or the shot's result. `no_goal` also
/// while the ball lies still outside the goal area, still in play: the shot failed, and
/// the kicker may play the ball again (the paper's letter w7, "failed for shooting").
enum class RefereeSignal { none, goal, no_goal };

/// The field as the robot knows it (field frame, docs/design.md).
struct FieldInfo {
  double goal_line_x_m = 4.5;      ///< x of the attacked goal line
  double goal_half_width_m = 1.3;  ///< inner half width between the posts
  double post_radius_m = 0.05;
  double ball_radius_m = 0.07;
};

/// The shoot-direction planner (behavior/shot_planner.hpp): the paper's widest gap, or the
/// aim with the highest goal probability under the robot's own kick error.
struct ShotPlannerParams {
  enum class Method { widest_gap, max_probability };
  Method method = Method::widest_gap;
  /// widest_gap: margin for the kick's lateral error at the goal line (measured sd ~0.09 m
  /// before post sightings).
  double aim_error_m = 0.15;
  // max_probability: the planner's model of its kick, the ball and the keeper.
  double contact_sd_rad = 0.43 * M_PI / 180.0;  ///< the contact's own spread (measured)
  double kick_speed_mps = 3.36;                 ///< ball speed of a full kick (measured)
  double ball_decel_mps2 = 0.57;                ///< rolling deceleration (the calibrated ball)
  double keeper_speed_mps = 0.3;   ///< how fast the keeper covers ground after the kick
  double keeper_reaction_s = 0.3;  ///< before it starts to
  /// Not from the params file: the robot profile's execution error, set by sim.
  double direction_sd_rad = 0.0;  ///< kick direction sd (profile kick.direction_sd_deg)
  double speed_rel_sd = 0.0;      ///< relative kick speed sd
  double zone_yaw_rad = 0.0;      ///< the kick zone's heading half-width the robot kicks in
};

/// How the belief tracks the keeper and filters sightings (behavior/world_belief.hpp).
struct BeliefParams {
  double keeper_window_s = 6.0;           ///< keeper sightings kept this long
  double keeper_velocity_window_s = 1.0;  ///< keeper velocity fitted over this window
  double keeper_lead_s = 1.5;             ///< the keeper's interval is led this far ahead
  double ball_jump_m =
      0.5;  ///< a ball seen this far from the believed one while looking away is false
  double post_match_m = 0.6;  ///< a post sighting this far from the believed post is false
  /// Once the ball is lost (symbolizer.lost_frames), a sighting this far from the believed
  /// (stale) ball is taken even while looking away: the ball was bumped (a fall, a touch).
  double lost_ball_jump_m = 2.0;
};

/// Thresholds of the symboliser and the options, with their units. Read from
/// assets/behavior/params.yaml (behavior/behavior_params.hpp); the defaults here equal that
/// file (a test holds them together).
struct BehaviorParams {
  int lost_frames = 10;            ///< w2 after this many frames without the ball
  double near_m = 0.55;            ///< w3 when the ball is closer than this
  double near_exit_m = 0.70;       ///< hysteresis: w3 stays true until farther than this
  double aligned_rad = 0.10;       ///< w4: heading error to the target line
  double aligned_offset_m = 0.05;  ///< w4: lateral offset from the target line
  double kick_spot_x_m = 0.15;     ///< ball centre ahead of the robot origin for a kick
  /// The kick zone (w5): tolerances around the kick spot, and the part of the zone the
  /// robot lines up to before it stops. Not from the params file: the robot profile's
  /// (robot/robot_profile.hpp), set by sim; the defaults are profiles/ideal's.
  robot::KickZone kick_zone;
  double approach_standoff_m = 0.30;  ///< q1/q2 stop this far behind the ball
  double ball_clearance_m = 0.25;     ///< keep the body this far from the ball while circling
  /// q1/q2 stand and sweep the head for the ball after this many frames of looking where it
  /// was without seeing it (the paper's q2 has no way out on w2)
  int search_after_frames = 30;
  double look_goal_s = 1.8;        ///< q2 looks at the left post, right post and keeper this long
  double scan_turn_after_s = 4.0;  ///< q0 turns after scanning this long
  double kick_strength = 1.0;      ///< 0.3..1: the strongest kick the behaviour plays
  double kick_arrive_speed_mps = 5.0;  ///< the ball should arrive at the target this fast
  ShotPlannerParams shot;
  BeliefParams belief;
  /// Not thresholds: the kicker's body, which sim sets from the robot model (never read from
  /// the params file). Each sole's lateral offset from the robot origin (the hips' y offset):
  double foot_y_m = 0.045;
  /// The camera's height above the ground, standing with the head at zero:
  double camera_height_m = 0.465;
};

struct BehaviorInput {
  double time_s = 0.0;
  vision::Percepts percepts;
  robot::Pose2 odometry;  ///< believed robot pose in the field
  bool kicking = false;   ///< a kick motion is playing
  int kicks_done = 0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< current walk velocity (vx, vy, omega)
  bool fallen = false;  ///< down (falling, lying, getting up): requests are ignored meanwhile
  RefereeSignal signal = RefereeSignal::none;
};

/// One tick of the trace (docs/design.md, trace.jsonl).
struct TraceEntry {
  double time_s = 0.0;
  std::string state_path;                            ///< e.g. "q2/look_goal"
  std::string letter;                                ///< e.g. "w3"
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  ///< aim point, field frame
  robot::MotionRequest motion;
  robot::HeadRequest head;
  bool fallen = false;  ///< the robot was down during this tick
};

struct BehaviorOutput {
  robot::MotionRequest motion;
  robot::HeadRequest head;
  TraceEntry trace;
  /// The shot planner's aim along the goal line from its mid point (+ toward the left post),
  /// once chosen; a policy without a planner leaves it empty.
  std::optional<double> aim_y_m;
  /// The policy has ended its play (the automaton is in a final state): it will not touch
  /// the ball again, so a trial whose ball lies still can end (sim/episode/referee.hpp).
  bool finished = false;
};

}  // namespace spotkick::behavior
