#include "sim/keeper_agent.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "robot/figure_bounds.hpp"
#include "robot/kinematics.hpp"

namespace spotkick::sim {

namespace {

double approach(double x, double target, double max_step) {
  return x + std::clamp(target - x, -max_step, max_step);
}

// Seconds in which the side-step speed command would close the distance to the target
// (a proportional command, capped by the speed limit; the gait adds its acceleration limit).
constexpr double kResponseS = 0.15;
constexpr double kDiveTiltRad = 1.2;      // how far a dive tips the body over
constexpr double kDiveTiltRateRadps = 4.0;

}  // namespace

robot::GaitParams keeper_gait_params(const robot::GaitParams& kicker) {
  robot::GaitParams g = kicker;
  g.max_vy_mps = 0.30;  // 5.4 cm a step: within the hip roll limits of the kicker's legs
  g.step_period_s = 0.18;
  g.accel_mps2 = 2.0;
  g.slip_sigma = 0.0;  // it must stay on its line
  g.slip_yaw_sigma_rad = 0.0;
  return g;
}

KeeperAgent::KeeperAgent(const Scenario& s, const robot::RobotModel& model,
                         const robot::MotionLibrary& motions, Rng rng)
    : def_(s.keeper), model_(model), goal_x_(s.goal_line_x()), spot_(s.ball.spot), rng_(rng) {
  if (!present()) return;
  const robot::GaitParams gait = keeper_gait_params(s.kicker.gait);
  {
    // The standing figure's size, in its own ground frame (x forward, y left).
    const robot::GaitPlayer standing(model, gait, {}, Rng(0), &motions);
    const Eigen::AlignedBox3d box = robot::visual_bounds(
        model, robot::forward_kinematics(model, standing.joint_angles(),
                                         standing.world_from_root()));
    if (box.isEmpty()) throw InputError(model.name() + ": the keeper model has no visual shapes");
    half_width_ = std::max(-box.min().y(), box.max().y());
    height_ = box.max().z();
    // Facing -x, its back (own -x) is toward the goal: heels on the goal line.
    line_x_ = goal_x_ + box.min().x();
  }
  ankle_height_ = robot::LegGeometry::from_model(model, 'l').ankle_height_m;
  for (const char* foot : {"l_foot", "r_foot"})
    if (model.link_index(foot) < 0)
      throw InputError(model.name() + ": the keeper needs a link named '" + foot + "'");
  left_foot_ = model.link_index("l_foot");
  right_foot_ = model.link_index("r_foot");
  half_goal_ = std::max(0.0, 0.5 * s.goal.width_m - half_width_);
  double y = def_.y_m;
  if (def_.script == KeeperScript::sway) y += def_.amplitude_m * std::sin(def_.phase_rad);
  walk_target_ = y;
  speed_limit_ = gait.max_vy_mps;
  if (def_.script == KeeperScript::random_walk) speed_limit_ = std::min(speed_limit_, def_.speed_mps);
  if (def_.script == KeeperScript::track_ball)
    speed_limit_ = std::min(speed_limit_, def_.max_speed_mps);
  dive_delay_s_ = def_.reaction_delay_s;
  if (def_.script == KeeperScript::dive && def_.reaction_jitter_s > 0)
    dive_delay_s_ = std::max(0.0, def_.reaction_delay_s + def_.reaction_jitter_s * rng_.normal());
  gait_.emplace(model, gait, robot::Pose2{line_x_, y, M_PI}, Rng(0), &motions);
  update_links();
}

double KeeperAgent::script_target(double now, const Eigen::Vector3d& seen) {
  switch (def_.script) {
    case KeeperScript::sway:
      return def_.y_m +
             def_.amplitude_m * std::sin(2.0 * M_PI * now / def_.period_s + def_.phase_rad);
    case KeeperScript::random_walk:
      if (now >= next_pick_s_) {
        walk_target_ = def_.y_m + rng_.uniform(-def_.amplitude_m, def_.amplitude_m);
        next_pick_s_ = now + def_.period_s;
      }
      return walk_target_;
    case KeeperScript::track_ball:
      return std::clamp(seen.y() + def_.noise_m * rng_.normal(), -half_goal_, half_goal_);
    case KeeperScript::none:
    case KeeperScript::static_pose:
    case KeeperScript::dive:
      break;
  }
  return def_.y_m;
}

void KeeperAgent::step(double t, double dt, const Eigen::Vector3d& ball_p,
                       const Eigen::Vector3d& ball_v) {
  if (!present()) return;
  const double now = t + dt;
  if (!in_play_since_ && (ball_p.head<2>() - spot_).norm() > 0.05) in_play_since_ = now;
  seen_.push_back({now, Eigen::Vector3d(ball_p.x(), ball_p.y(), 0.0)});
  // The newest observation at least reaction_delay_s old is what the keeper "sees".
  while (seen_.size() > 1 && seen_[1].first <= now - def_.reaction_delay_s) seen_.pop_front();

  const robot::HeadRequest head;
  robot::MotionRequest request;
  if (def_.script == KeeperScript::dive && !dive_target_ && in_play_since_ &&
      now - *in_play_since_ >= dive_delay_s_) {
    // Straight-line prediction from the ball's velocity when the keeper reacts.
    const double vx = ball_v.x();
    const double y_cross =
        vx > 0.1 ? ball_p.y() + ball_v.y() / vx * (goal_x_ - ball_p.x()) : ball_p.y();
    dive_target_ = std::clamp(y_cross, -half_goal_, half_goal_);
    dive_y_ = gait_->pose().y;
    dive_toward_plus_y_ = *dive_target_ >= dive_y_;
    // Facing -x, the keeper's own right is the field's +y.
    request.kind = robot::MotionRequest::Kind::dive;
    request.dive.side = dive_toward_plus_y_ ? robot::Foot::right : robot::Foot::left;
    gait_->step(dt, request, head);
    // The file's last key stands the robot up again; a fallen keeper stays in the held pose.
    const robot::Motion& dive = *gait_->motion();
    dive_hold_end_s_ = dive.duration_s() - dive.keys.back().duration_s;
  } else if (dive_target_) {
    if (gait_->motion_time() + dt <= dive_hold_end_s_)
      gait_->step(dt, request, head);
    else if (dive_y_ == *dive_target_ && std::abs(tilt_) == kDiveTiltRad)
      return;  // at rest on the ground: nothing moves any more
  } else {
    const double error = script_target(now, seen_.front().second) - gait_->pose().y;
    request.kind = robot::MotionRequest::Kind::walk;
    // The keeper's own left is the field's -y.
    request.walk.vy_mps = -std::clamp(error / kResponseS, -speed_limit_, speed_limit_);
    gait_->step(dt, request, head);
  }
  if (dive_target_) {
    dive_y_ = approach(dive_y_, *dive_target_, def_.dive_speed_mps * dt);
    const double side = dive_toward_plus_y_ ? 1.0 : -1.0;
    // A positive roll about the keeper's own x axis (facing -x) tips it toward field +y.
    tilt_ = approach(tilt_, side * kDiveTiltRad, kDiveTiltRateRadps * dt);
  } else {
    // Standing still (no step, no speed) the joint angles and pose repeat: skip the FK.
    const bool still = !gait_->stepping() && gait_->velocity().isZero(0.0);
    const bool unchanged = still && was_still_;
    was_still_ = still;
    if (unchanged) return;
  }
  update_links();
}

void KeeperAgent::update_links() {
  Eigen::Isometry3d world_from_root;
  if (!dive_target_) {
    pose_ = gait_->pose().to_isometry();
    world_from_root = gait_->world_from_root();
  } else {
    pose_ = robot::Pose2{line_x_, dive_y_, M_PI}.to_isometry() *
            Eigen::AngleAxisd(tilt_, Eigen::Vector3d::UnitX());
    // The pelvis stands as high above the ground as the file's bent support leg (the one
    // away from the dive) holds it; the body tips about the ground line under the feet, and
    // where the outstretched leg and arm would go through the carpet it rests on its lowest
    // point instead.
    const std::vector<Eigen::Isometry3d> in_root = robot::forward_kinematics(
        model_, gait_->joint_angles(), Eigen::Isometry3d::Identity());
    const int support = dive_toward_plus_y_ ? left_foot_ : right_foot_;
    const double sole_z = (in_root[support] * Eigen::Vector3d(0, 0, -ankle_height_)).z();
    world_from_root = pose_ * Eigen::Translation3d(0, 0, -sole_z);
    links_.resize(in_root.size());
    for (size_t i = 0; i < in_root.size(); ++i) links_[i] = world_from_root * in_root[i];
    const double lowest = robot::visual_bounds(model_, links_).min().z();
    if (lowest < 0)
      for (Eigen::Isometry3d& link : links_) link.translation().z() -= lowest;
    return;
  }
  links_ = robot::forward_kinematics(model_, gait_->joint_angles(), world_from_root);
}

}  // namespace spotkick::sim
