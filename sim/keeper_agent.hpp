// The scripted goalkeeper: where its figure stands each physics step. It stays on its goal
// line (only y changes) until the kick, as the rules require. Scripts, each seeded:
//   static       at y_m
//   sway         y = y_m + amplitude_m * sin(2 pi t / period_s + phase)
//   random_walk  toward a new uniform target in y_m +- amplitude_m every period_s, at speed_mps
//   track_ball   toward the ball's y seen reaction_delay_s ago with noise_m Gaussian noise,
//                at most max_speed_mps
//   dive         at y_m until the ball is in play, then after reaction_delay_s (drawn per
//                episode with std-dev reaction_jitter_s) toward the predicted crossing point
//                at dive_speed_mps, tipping over sideways
#pragma once

#include <Eigen/Geometry>
#include <deque>

#include "common/rng.hpp"
#include "sim/scenario.hpp"

namespace spotkick::sim {

class KeeperAgent {
 public:
  KeeperAgent(const Scenario& scenario, Rng rng);

  /// Advances to time T_S + DT given the ball's true state (the agent applies its own delay
  /// and noise); returns the new pose.
  const Eigen::Isometry3d& step(double t_s, double dt, const Eigen::Vector3d& ball_position,
                                const Eigen::Vector3d& ball_velocity);
  /// The figure's ground pose (centre of its feet, facing the field).
  const Eigen::Isometry3d& pose() const { return pose_; }
  bool present() const { return def_.script != KeeperScript::none; }
  const KeeperDef& def() const { return def_; }

 private:
  void update_pose();

  KeeperDef def_;
  double line_x_, goal_x_, half_goal_;
  Eigen::Vector2d spot_;
  Rng rng_;
  double dive_delay_s_ = 0.0;  // this episode's reaction delay of the dive
  double y_ = 0.0;
  double tilt_ = 0.0;          // rad about the keeper's forward axis (dive)
  double walk_target_ = 0.0;   // random_walk
  double next_pick_s_ = 0.0;   // random_walk
  std::deque<std::pair<double, Eigen::Vector3d>> seen_;  // (time, ball position): track_ball's delay
  std::optional<double> in_play_since_;
  std::optional<double> dive_target_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
};

}  // namespace spotkick::sim
