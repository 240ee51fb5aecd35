// Kinematic gait playback, fed every physics step. Walking chains step cycles: the stance
// foot stays fixed on the ground while the robot frame moves at the commanded velocity; the
// swing foot travels on a lifted curve to where it must land, and every leg's angles come
// from leg IK (the walk files in assets/motions/ record this same gait at its limits; they
// document it and a test checks them against it, but walking is computed, not read). A kick
// plays the kick_left / kick_right motion file (joint keyframes generated off-line through
// leg IK by `spotkick gaitgen`, see gait_generator.hpp), its swing keys stretched by
// 1 / strength; a dive plays dive_left / dive_right at once (the keeper). Slip noise scales each
// step's real displacement against the odometry the robot believes. The robot profile's
// execution errors live here too: each kick's direction error (the body turns about the
// expected ball during the wind-up) and speed error (the swing's speed), and falls (at a
// step's start or a kick's end: tip over, lie, play get_up, stand where it fell).
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>

#include "common/rng.hpp"
#include "robot/gait_params.hpp"
#include "robot/kinematics.hpp"
#include "robot/motion_library.hpp"
#include "robot/motion_request.hpp"
#include "robot/pose2.hpp"
#include "robot/robot_model.hpp"

namespace spotkick::robot {

class GaitPlayer {
 public:
  /// MOTIONS (kept by the caller, e.g. loaded once per batch from assets/motions/) supplies
  /// the kicks; without it the player makes the same motions in memory with the generator.
  /// Throws InputError when the kicks were solved for another pelvis height than PARAMS'.
  GaitPlayer(const RobotModel& model, GaitParams params, Pose2 start, Rng slip_rng,
             const MotionLibrary* motions = nullptr);

  /// The generator of the kick execution error (GaitParams::kick_*_sd); independent of the
  /// slip's so a profile without kick error leaves every step as it was. A kick's direction
  /// error turns the whole body about the expected ball position during the wind-up
  /// (odometry does not see it), so the swing meets the ball turned, through contact; its speed
  /// error scales the swing keys' speed.
  void set_kick_rng(Rng rng) { kick_rng_ = rng; }

  /// The generator of falls (GaitParams::fall_*): one uniform draw at every step start and
  /// every kick's end, whatever the probabilities.
  void set_fall_rng(Rng rng) { fall_rng_ = rng; }

  /// Down: falling, lying or getting up. Requests are ignored until it stands again.
  bool fallen() const { return fall_ != FallPhase::none; }
  int falls() const { return falls_; }
  /// The body's tilt now (rad, + forward), 0 when upright.
  double fall_tilt_rad() const { return tilt_; }

  /// The error drawn for the playing (or last) kick.
  struct KickError {
    double yaw_offset_rad = 0.0;  ///< the body's turn about the expected ball
    double speed_scale = 1.0;     ///< the swing's speed factor
  };
  const KickError& kick_error() const { return kick_error_; }

  /// Advances DT seconds under REQUEST and HEAD.
  void step(double dt, const MotionRequest& request, const HeadRequest& head);

  /// Joint angles now, indexed like the model's joints.
  const JointAngles& joint_angles() const { return q_; }
  /// World pose of the root link (the pelvis).
  Eigen::Isometry3d world_from_root() const;
  /// Robot frame (ground, between the feet) in the world: the real pose.
  const Pose2& pose() const { return pose_; }
  /// Where the robot believes it is: start pose plus commanded motion (no slip).
  const Pose2& odometry() const { return odometry_; }
  /// Pelvis pose in the robot frame (for the camera pose behaviour knows).
  Eigen::Isometry3d robot_from_root() const;

  bool kicking() const { return playing_ && playing_kind_ == MotionRequest::Kind::kick; }
  bool diving() const { return playing_ && playing_kind_ == MotionRequest::Kind::dive; }
  /// The playing kick or dive motion, null when walking or standing.
  const Motion* motion() const { return playing_; }
  /// Seconds into the playing motion (0 when none plays).
  double motion_time() const { return motion_time_; }
  bool stepping() const { return stepping_; }
  /// The foot swinging in the current (or last) step, and the step's phase 0..1.
  Foot swing_foot() const { return swing_; }
  double step_phase() const;
  /// The motions this player plays.
  const MotionLibrary& motions() const { return *motions_; }
  /// Number of kicks finished (behaviour watches it to know a kick ended).
  int kicks_done() const { return kicks_done_; }
  int dives_done() const { return dives_done_; }
  const GaitParams& params() const { return params_; }
  const Eigen::Vector3d& velocity() const { return velocity_; }

 private:
  void update_velocity(double dt, const WalkRequest& target);
  void advance_walk(double dt);
  void start_step();
  void solve_legs();
  Pose2 nominal_foot(const Pose2& robot, Foot foot) const;
  const LegGeometry& geom(Foot f) const { return f == Foot::left ? left_geom_ : right_geom_; }

  const RobotModel& model_;
  GaitParams params_;
  LegJoints left_, right_;
  LegGeometry left_geom_, right_geom_;
  int head_pan_ = -1, head_tilt_ = -1;
  Rng rng_;
  Rng kick_rng_{0x6b69636b};
  KickError kick_error_;
  Foot kick_foot_ = Foot::right;
  double kick_turn_s_ = 0.0;   // the wind-up's length: the turn is complete when the swing starts
  double kick_turned_ = 0.0;   // how far the body has turned so far
  double kick_spot_x_ = 0.15;  // the turn's pivot ahead of the robot origin
  void turn_by_kick_error();
  std::shared_ptr<const MotionLibrary> own_motions_;  // made when none was passed in
  const MotionLibrary* motions_ = nullptr;

  JointAngles q_;
  Pose2 pose_, odometry_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();  // vx, vy, omega
  double slip_scale_ = 1.0, slip_yaw_rate_ = 0.0;
  Pose2 foot_[2];  // world placement of each foot (index 0 left, 1 right)
  Pose2 swing_from_, swing_to_;
  Foot swing_ = Foot::left;
  bool stepping_ = false;
  double step_time_ = 0.0;
  void play(const Motion& motion, MotionRequest::Kind kind, double stretch);
  void start_kick(const KickRequest& kick);
  bool falls_now(double probability);  // one draw
  void advance_motion(double dt);      // a kick or dive playing
  bool falls_instead_of_stepping();    // draws the fall of a step about to start
  void start_fall(bool forward);
  void advance_fall(double dt);

  enum class FallPhase { none, falling, lying, getting_up };
  Rng fall_rng_{0x66616c6c};
  FallPhase fall_ = FallPhase::none;
  double fall_time_ = 0.0;  // s into the phase
  bool fall_forward_ = true;
  double tilt_ = 0.0;                  // rad about the ground line under toes (+) or heels (-)
  double toe_x_ = 0.0, heel_x_ = 0.0;  // the standing figure's front and back, robot frame
  JointAngles fall_from_q_;            // the joint angles when the fall began
  JointAngles fall_to_q_;  // where the fall takes them this step (kept to reuse its memory)
  const Motion* get_up_ = nullptr;  // the motion library's get_up
  int falls_ = 0;

  const Motion* playing_ = nullptr;  // the playing kick or dive motion, null when walking
  MotionRequest::Kind playing_kind_ = MotionRequest::Kind::stand;
  double motion_time_ = 0.0;
  double motion_stretch_ = 1.0;  // a kick's swing keys last this many times their file duration
  int kicks_done_ = 0;
  int dives_done_ = 0;
};

}  // namespace spotkick::robot
