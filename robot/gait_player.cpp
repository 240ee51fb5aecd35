#include "robot/gait_player.hpp"
#include "common/angles.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "robot/figure_bounds.hpp"

namespace spotkick::robot {

namespace {

constexpr int kLeft = 0, kRight = 1;
// A fall: the body tips over about the edge of its feet in kFallS (a 0.5 m body falls over
// in about half a second) to kFallTiltRad (80 degrees: lying, propped on its arms).
constexpr double kFallS = 0.6;
constexpr double kFallTiltRad = 1.4;
int index_of(Foot f) { return f == Foot::left ? kLeft : kRight; }
Foot other(Foot f) { return f == Foot::left ? Foot::right : Foot::left; }

double approach(double x, double target, double max_delta) {
  return x + std::clamp(target - x, -max_delta, max_delta);
}

}  // namespace

GaitPlayer::GaitPlayer(const RobotModel& model, GaitParams params, Pose2 start, Rng slip_rng,
                       const MotionLibrary* motions)
    : model_(model),
      params_(params),
      left_(LegJoints::find(model, 'l')),
      right_(LegJoints::find(model, 'r')),
      left_geom_(LegGeometry::from_model(model, 'l')),
      right_geom_(LegGeometry::from_model(model, 'r')),
      head_pan_(model.require_joint("head_pan", model.name())),
      head_tilt_(model.require_joint("head_tilt", model.name())),
      rng_(slip_rng),
      q_(model.joints().size(), 0.0),
      pose_(start),
      odometry_(start) {
  if (!motions) {
    own_motions_ = std::make_shared<const MotionLibrary>(MotionLibrary::generated(model));
    motions = own_motions_.get();
  }
  motions_ = motions;
  get_up_ = &motions_->get("get_up");
  for (Foot f : {Foot::left, Foot::right}) {
    const Motion& k = motions_->kick(f);
    if (std::abs(k.pelvis_height_m - params_.hip_height_m) > 1e-6)
      throw InputError("gait: motion '" + k.name + "' was solved for a pelvis height of " +
                       std::to_string(k.pelvis_height_m) + " m, the gait walks at " +
                       std::to_string(params_.hip_height_m) + " m (run spotkick gaitgen)");
  }
  foot_[kLeft] = nominal_foot(pose_, Foot::left);
  foot_[kRight] = nominal_foot(pose_, Foot::right);
  q_[head_tilt_] = HeadRequest{}.tilt_rad;
  solve_legs();
  // The ground lines a fall tips about: the standing figure's front and back.
  const Eigen::AlignedBox3d box =
      visual_bounds(model_, forward_kinematics(model_, q_, robot_from_root()));
  if (!box.isEmpty()) {
    toe_x_ = box.max().x();
    heel_x_ = box.min().x();
  }
}

Pose2 GaitPlayer::nominal_foot(const Pose2& robot, Foot foot) const {
  return robot.moved(0.0, geom(foot).hip_in_root.y(), 0.0);
}

double GaitPlayer::step_phase() const { return std::min(1.0, step_time_ / params_.step_period_s); }

Eigen::Isometry3d GaitPlayer::robot_from_root() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation().z() = params_.hip_height_m;
  return t;
}

Eigen::Isometry3d GaitPlayer::world_from_root() const {
  if (tilt_ == 0.0) return pose_.to_isometry() * robot_from_root();
  // Tipped about the ground line under the toes (forward) or the heels (backward).
  const double pivot = tilt_ > 0 ? toe_x_ : heel_x_;
  return pose_.to_isometry() * Eigen::Translation3d(pivot, 0, 0) *
         Eigen::AngleAxisd(tilt_, Eigen::Vector3d::UnitY()) * Eigen::Translation3d(-pivot, 0, 0) *
         robot_from_root();
}

void GaitPlayer::update_velocity(double dt, const WalkRequest& target) {
  const double dv = params_.accel_mps2 * dt;
  velocity_.x() = approach(velocity_.x(),
                           std::clamp(target.vx_mps, params_.min_vx_mps, params_.max_vx_mps), dv);
  velocity_.y() = approach(velocity_.y(),
                           std::clamp(target.vy_mps, -params_.max_vy_mps, params_.max_vy_mps), dv);
  velocity_.z() = approach(
      velocity_.z(),
      std::clamp(target.omega_radps, -params_.max_omega_radps, params_.max_omega_radps), dv / 0.1);
}

void GaitPlayer::start_step() {
  stepping_ = true;
  step_time_ = 0.0;
  swing_ = other(swing_);
  // Slip: this step's real displacement differs from the commanded one by a seeded factor.
  slip_scale_ = 1.0 + params_.slip_sigma * rng_.normal();
  // Yaw slip grows with how hard the step is driven: a step that only brings the feet home
  // does not slip (else standing still would never settle and a kick could not start).
  const double effort = std::min(1.0, std::abs(velocity_.x()) / params_.max_vx_mps +
                                          std::abs(velocity_.y()) / params_.max_vy_mps +
                                          std::abs(velocity_.z()) / params_.max_omega_radps);
  slip_yaw_rate_ = effort * params_.slip_yaw_sigma_rad * rng_.normal() / params_.step_period_s;
  swing_from_ = foot_[index_of(swing_)];
  // Land where the nominal stance will be when the step ends, at the current velocity.
  const double t = params_.step_period_s;
  const Pose2 end = pose_.moved(velocity_.x() * t * slip_scale_, velocity_.y() * t * slip_scale_,
                                velocity_.z() * t * slip_scale_ + slip_yaw_rate_ * t);
  swing_to_ = nominal_foot(end, swing_);
}

void GaitPlayer::advance_walk(double dt) {
  const double c = slip_scale_;
  pose_ = pose_.moved(velocity_.x() * dt * c, velocity_.y() * dt * c,
                      velocity_.z() * dt * c + slip_yaw_rate_ * dt);
  odometry_ = odometry_.moved(velocity_.x() * dt, velocity_.y() * dt, velocity_.z() * dt);
  step_time_ += dt;
  const double s = std::min(1.0, step_time_ / params_.step_period_s);
  const double e = cosine_ease(s);
  Pose2& swing = foot_[index_of(swing_)];
  swing.x = swing_from_.x + e * (swing_to_.x - swing_from_.x);
  swing.y = swing_from_.y + e * (swing_to_.y - swing_from_.y);
  swing.yaw = wrap_angle(swing_from_.yaw + e * wrap_angle(swing_to_.yaw - swing_from_.yaw));
  if (s >= 1.0) stepping_ = false;
}

void GaitPlayer::step(double dt, const MotionRequest& request, const HeadRequest& head) {
  q_[head_pan_] = approach(q_[head_pan_], head.pan_rad, params_.head_speed_radps * dt);
  q_[head_tilt_] = approach(q_[head_tilt_], head.tilt_rad, params_.head_speed_radps * dt);
  const Joint& pan = model_.joints()[head_pan_];
  const Joint& tilt = model_.joints()[head_tilt_];
  q_[head_pan_] = std::clamp(q_[head_pan_], pan.lower_rad, pan.upper_rad);
  q_[head_tilt_] = std::clamp(q_[head_tilt_], tilt.lower_rad, tilt.upper_rad);

  if (fallen()) {
    advance_fall(dt);
    return;
  }
  if (playing_) return advance_motion(dt);
  if (request.kind == MotionRequest::Kind::dive) {
    stepping_ = false;
    velocity_.setZero();  // a fall ends the walk
    play(motions_->get(request.dive.side == Foot::left ? "dive_left" : "dive_right"),
         MotionRequest::Kind::dive, 1.0);
    solve_legs();
    return;
  }
  const WalkRequest target =
      request.kind == MotionRequest::Kind::walk ? request.walk : WalkRequest{};
  update_velocity(dt, target);
  const bool moving = velocity_.norm() > 1e-6;
  const auto home = [&](Foot f) {
    const Pose2 n = nominal_foot(pose_, f);
    return std::hypot(foot_[index_of(f)].x - n.x, foot_[index_of(f)].y - n.y) < 1e-4;
  };
  const bool feet_home = home(Foot::left) && home(Foot::right);
  if (!stepping_ && (moving || !feet_home)) {
    if (falls_instead_of_stepping()) return;
    start_step();
  }
  if (stepping_) {
    advance_walk(dt);
  } else if (request.kind == MotionRequest::Kind::kick) {
    start_kick(request.kick);
  }
  solve_legs();
}

void GaitPlayer::start_kick(const KickRequest& kick) {
  // The execution error of this kick: both draws always, so the stream does not depend on
  // the sd values; a zero sd leaves the kick exactly as the file plays it.
  const double yaw = kick_rng_.normal(), speed = kick_rng_.normal();
  kick_error_.yaw_offset_rad = params_.kick_direction_sd_rad * yaw;
  // A swing 50 % slower or faster is already a different kick, not an error of this one.
  kick_error_.speed_scale = std::clamp(1.0 + params_.kick_speed_rel_sd * speed, 0.5, 1.5);
  kick_foot_ = kick.foot;
  kick_spot_x_ = kick.spot_x_m;
  const Motion& motion = motions_->kick(kick.foot);
  const double stretch = 1.0 / (std::clamp(kick.strength, 0.3, 1.0) * kick_error_.speed_scale);
  // The body turns over the wind-up, before the swing starts.
  kick_turn_s_ = 0.0;
  for (const Keyframe& key : motion.keys) {
    if (key.swing) break;
    kick_turn_s_ += key.duration_s;
  }
  kick_turned_ = 0.0;
  play(motion, MotionRequest::Kind::kick, stretch);
}

void GaitPlayer::turn_by_kick_error() {
  if (kick_error_.yaw_offset_rad == 0.0 || kick_turn_s_ <= 0.0) return;
  const double ramp = std::min(1.0, motion_time_ / kick_turn_s_);
  const double d = ramp * kick_error_.yaw_offset_rad - kick_turned_;
  if (d == 0.0) return;
  kick_turned_ += d;
  // A rotation by D about where the robot expects the ball (so the swing meets it turned but
  // at the same point of the foot): the robot frame and both feet turn with it.
  const double side = kick_foot_ == Foot::left ? 1.0 : -1.0;
  const Pose2 pivot = pose_.moved(kick_spot_x_, side * geom(kick_foot_).hip_in_root.y(), 0.0);
  const double c = std::cos(d), s = std::sin(d);
  const auto turn = [&](Pose2& p) {
    const double x = p.x - pivot.x, y = p.y - pivot.y;
    p = Pose2{pivot.x + c * x - s * y, pivot.y + s * x + c * y, wrap_angle(p.yaw + d)};
  };
  turn(pose_);
  turn(foot_[kLeft]);
  turn(foot_[kRight]);
}

void GaitPlayer::advance_motion(double dt) {
  motion_time_ += dt;
  if (playing_kind_ == MotionRequest::Kind::kick) turn_by_kick_error();
  if (motion_time_ >= playing_->duration_s(motion_stretch_)) {
    if (playing_kind_ == MotionRequest::Kind::dive) {
      ++dives_done_;
      // A dive may start mid-step; its file ends standing, with the feet home.
      foot_[kLeft] = nominal_foot(pose_, Foot::left);
      foot_[kRight] = nominal_foot(pose_, Foot::right);
    } else {
      ++kicks_done_;
    }
    playing_ = nullptr;
    motion_time_ = 0.0;
    // A kick can end on the ground (the draw comes after the ball has left).
    if (playing_kind_ == MotionRequest::Kind::kick && falls_now(params_.fall_per_kick)) {
      start_fall(fall_rng_.uniform() < 0.5);
      return;
    }
  }
  solve_legs();
}

bool GaitPlayer::falls_instead_of_stepping() {
  const double speed = std::max(std::abs(velocity_.x()) / params_.max_vx_mps,
                                std::abs(velocity_.y()) / params_.max_vy_mps);
  const double turn = std::abs(velocity_.z()) / params_.max_omega_radps;
  if (!falls_now(params_.fall_per_step + params_.fall_per_step_speed * speed * speed +
                 params_.fall_per_step_turn * turn * turn))
    return false;
  // Walking forward it falls forward, backward backward; on the spot either way.
  start_fall(velocity_.x() > 1e-9 || (velocity_.x() > -1e-9 && fall_rng_.uniform() < 0.5));
  return true;
}

bool GaitPlayer::falls_now(double probability) { return fall_rng_.uniform() < probability; }

void GaitPlayer::start_fall(bool forward) {
  fall_ = FallPhase::falling;
  fall_time_ = 0.0;
  fall_forward_ = forward;
  fall_from_q_ = q_;
  stepping_ = false;
  velocity_.setZero();
  ++falls_;
}

void GaitPlayer::advance_fall(double dt) {
  fall_time_ += dt;
  const double side = fall_forward_ ? 1.0 : -1.0;
  if (fall_ == FallPhase::falling) {
    // Accelerating over (a body tipping about its feet), into the get-up file's first pose.
    const double s = std::min(1.0, fall_time_ / kFallS);
    tilt_ = side * kFallTiltRad * s * s;
    // Toward the get-up motion's first pose; the joints it does not drive (the head) toward
    // where their controller has them now.
    fall_to_q_ = q_;  // same size: no allocation
    get_up_->sample(0.0, 1.0, fall_to_q_);
    const double e = cosine_ease(s);
    for (size_t j = 0; j < q_.size(); ++j)
      q_[j] = fall_from_q_[j] + e * (fall_to_q_[j] - fall_from_q_[j]);
    if (s >= 1.0) {
      fall_ = FallPhase::lying;
      fall_time_ = 0.0;
    }
  } else if (fall_ == FallPhase::lying) {
    if (fall_time_ >= params_.fall_lie_s) {
      fall_ = FallPhase::getting_up;
      fall_time_ = 0.0;
    }
  } else {
    const double s = std::min(1.0, fall_time_ / get_up_->duration_s());
    get_up_->sample(fall_time_, 1.0, q_);
    tilt_ = side * kFallTiltRad * (1.0 - cosine_ease(s));
    if (s >= 1.0) {  // standing again, feet home, where it fell
      fall_ = FallPhase::none;
      tilt_ = 0.0;
      foot_[kLeft] = nominal_foot(pose_, Foot::left);
      foot_[kRight] = nominal_foot(pose_, Foot::right);
      solve_legs();
    }
  }
}

void GaitPlayer::play(const Motion& motion, MotionRequest::Kind kind, double stretch) {
  playing_ = &motion;
  playing_kind_ = kind;
  motion_stretch_ = stretch;
  motion_time_ = 0.0;
}

void GaitPlayer::solve_legs() {
  const Eigen::Isometry3d root_from_world = world_from_root().inverse();
  const double lift_e =
      stepping_ ? std::sin(M_PI * std::min(1.0, step_time_ / params_.step_period_s)) : 0.0;
  if (playing_) {  // the motion file drives both legs (a kick's support leg stands)
    playing_->sample(motion_time_, motion_stretch_, q_);
    return;
  }
  for (Foot f : {Foot::left, Foot::right}) {
    const LegJoints& joints = f == Foot::left ? left_ : right_;
    const Pose2& foot = foot_[index_of(f)];
    const double lift = (stepping_ && f == swing_) ? params_.step_height_m * lift_e : 0.0;
    const Eigen::Vector3d ankle_world(foot.x, foot.y, geom(f).ankle_height_m + lift);
    const auto angles = leg_inverse_kinematics(geom(f), root_from_world * ankle_world,
                                               wrap_angle(foot.yaw - pose_.yaw));
    // Out of reach cannot happen inside the gait limits; keep the last angles if it does.
    if (angles) set_leg(q_, joints, *angles);
  }
}

}  // namespace spotkick::robot
