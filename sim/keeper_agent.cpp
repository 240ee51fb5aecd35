#include "sim/keeper_agent.hpp"

#include <algorithm>
#include <cmath>

namespace spotkick::sim {

namespace {

double approach(double x, double target, double max_step) {
  return x + std::clamp(target - x, -max_step, max_step);
}

}  // namespace

KeeperAgent::KeeperAgent(const Scenario& s, Rng rng)
    : def_(s.keeper),
      line_x_(s.goal_line_x() - 0.5 * s.keeper.depth_m),
      goal_x_(s.goal_line_x()),
      half_goal_(0.5 * s.goal.width_m - 0.5 * s.keeper.width_m),
      spot_(s.ball.spot),
      rng_(rng),
      y_(s.keeper.y_m),
      walk_target_(s.keeper.y_m) {
  if (def_.script == KeeperScript::sway) y_ += def_.amplitude_m * std::sin(def_.phase_rad);
  dive_delay_s_ = def_.reaction_delay_s;
  if (def_.script == KeeperScript::dive && def_.reaction_jitter_s > 0)
    dive_delay_s_ = std::max(0.0, def_.reaction_delay_s + def_.reaction_jitter_s * rng_.normal());
  update_pose();
}

void KeeperAgent::update_pose() {
  pose_ = Eigen::Isometry3d::Identity();
  pose_.translation() = Eigen::Vector3d(line_x_, y_, 0.0);
  // Facing the field (-x); a dive tips the body about its forward axis.
  pose_.linear() = (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(tilt_, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
}

const Eigen::Isometry3d& KeeperAgent::step(double t, double dt, const Eigen::Vector3d& ball_p,
                                           const Eigen::Vector3d& ball_v) {
  const double now = t + dt;
  if (!in_play_since_ && (ball_p.head<2>() - spot_).norm() > 0.05) in_play_since_ = now;
  seen_.push_back({now, Eigen::Vector3d(ball_p.x(), ball_p.y(), 0.0)});
  // The newest observation at least reaction_delay_s old is what the keeper "sees".
  while (seen_.size() > 1 && seen_[1].first <= now - def_.reaction_delay_s) seen_.pop_front();
  const Eigen::Vector3d& seen = seen_.front().second;

  switch (def_.script) {
    case KeeperScript::none:
    case KeeperScript::static_pose:
      break;
    case KeeperScript::sway:
      y_ = def_.y_m +
           def_.amplitude_m * std::sin(2.0 * M_PI * now / def_.period_s + def_.phase_rad);
      break;
    case KeeperScript::random_walk:
      if (now >= next_pick_s_) {
        walk_target_ = def_.y_m + rng_.uniform(-def_.amplitude_m, def_.amplitude_m);
        next_pick_s_ = now + def_.period_s;
      }
      y_ = approach(y_, walk_target_, def_.speed_mps * dt);
      break;
    case KeeperScript::track_ball: {
      const double target = seen.y() + def_.noise_m * rng_.normal();
      y_ = approach(y_, std::clamp(target, -half_goal_, half_goal_), def_.max_speed_mps * dt);
      break;
    }
    case KeeperScript::dive:
      if (in_play_since_ && now - *in_play_since_ >= dive_delay_s_) {
        if (!dive_target_) {
          // Straight-line prediction from the ball's velocity when the keeper reacts.
          const double vx = ball_v.x();
          const double y_cross =
              vx > 0.1 ? ball_p.y() + ball_v.y() / vx * (goal_x_ - ball_p.x()) : ball_p.y();
          dive_target_ = std::clamp(y_cross, -half_goal_, half_goal_);
        }
        y_ = approach(y_, *dive_target_, def_.dive_speed_mps * dt);
        const double side = *dive_target_ >= y_ ? 1.0 : -1.0;
        // Facing -x, a positive roll about the keeper's own x axis tips it toward field +y.
        tilt_ = approach(tilt_, side * 1.2, 4.0 * dt);
      }
      break;
  }
  y_ = std::clamp(y_, -half_goal_ - def_.amplitude_m, half_goal_ + def_.amplitude_m);
  update_pose();
  return pose_;
}

}  // namespace spotkick::sim
