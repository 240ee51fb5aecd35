#include "sim/episode/referee.hpp"

#include <cmath>

namespace spotkick::sim {

Referee::Referee(const Scenario& s, RefereeParams params)
    : goal_x_(s.goal_line_x()),
      goal_half_width_(0.5 * s.goal.width_m),
      goal_height_(s.goal.height_m),
      touch_y_(0.5 * s.field.width_m),
      ball_r_(s.ball.radius_m),
      time_limit_(s.time_limit_s),
      area_depth_(s.field.goal_area_depth_m),
      area_half_width_(0.5 * s.field.goal_area_width_m),
      one_touch_(s.referee.one_touch),
      spot_(s.ball.spot),
      params_(params) {}

void Referee::decide(Outcome o, double t) {
  outcome_ = o;
  decided_at_ = t;
}

bool Referee::in_goal_area(const Eigen::Vector3d& p) const {
  // The goal line bounds the area too: a ball on it (not wholly over: that is decided) is in.
  return p.x() - ball_r_ >= goal_x_ - area_depth_ && std::abs(p.y()) + ball_r_ <= area_half_width_;
}

void Referee::observe(const BallObservation& obs) {
  if (outcome_) return;
  const double t = obs.time_s;
  const Eigen::Vector3d& p = obs.position;
  const bool in_play = record_.time_to_shot_s.has_value();

  if (obs.kicker_contact) {
    if (t - last_kicker_contact_ > kTouchGapS) ++record_.touches;
    last_kicker_contact_ = t;
  }
  if (!in_play && obs.keeper_xy) {
    if (!keeper_line_x_) keeper_line_x_ = obs.keeper_xy->x();
    if (*keeper_line_x_ - obs.keeper_xy->x() > kKeeperOffLineM) record_.keeper_penalty = true;
  }

  if (!in_play && (p.head<2>() - spot_).norm() > params_.in_play_m) {
    record_.time_to_shot_s = t;
    record_.keeper_at_shot = obs.keeper_xy;
  }
  if (record_.time_to_shot_s && t - *record_.time_to_shot_s <= params_.shot_speed_window_s)
    record_.shot_speed_mps = std::max(record_.shot_speed_mps, obs.velocity.norm());
  if (obs.keeper_contact && record_.time_to_shot_s) record_.keeper_touched = true;

  // Crossing of the goal line plane by the ball's centre, interpolated inside the step.
  if (last_ && !record_.crossing && last_->position.x() < goal_x_ && p.x() >= goal_x_) {
    const double s = (goal_x_ - last_->position.x()) / (p.x() - last_->position.x());
    const Eigen::Vector3d c = last_->position + s * (p - last_->position);
    record_.crossing = Eigen::Vector2d(c.y(), c.z());
    // The whole ball must fit between the posts and under the bar to count.
    crossed_inside_ =
        std::abs(c.y()) + ball_r_ <= goal_half_width_ && c.z() + ball_r_ <= goal_height_;
  }
  last_ = obs;

  if (p.x() >= goal_x_ + ball_r_ && record_.crossing) {
    if (crossed_inside_) return decide(Outcome::goal, t);
    return decide(record_.keeper_touched ? Outcome::save : Outcome::miss, t);
  }
  if (std::abs(p.y()) >= touch_y_ + ball_r_ || p.x() <= -goal_x_ - ball_r_)
    return decide(record_.keeper_touched ? Outcome::save : Outcome::out, t);
  if (in_play) {
    if (obs.velocity.norm() < params_.stop_speed_mps) {
      if (stopped_since_ < 0) stopped_since_ = t;
    } else {
      stopped_since_ = -1.0;
    }
    dead_ = stopped_since_ >= 0 && t - stopped_since_ >= params_.stop_time_s;
    // At rest: over in the goal area, under the one-touch rule, or once the kicker is done.
    if (dead_ && (one_touch_ || in_goal_area(p) || obs.kicker_finished))
      return decide(record_.keeper_touched ? Outcome::save : Outcome::miss, t);
  }
  if (t >= time_limit_) decide(Outcome::timeout, t);
}

}  // namespace spotkick::sim
